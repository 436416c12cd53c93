/* ARexx built-ins (Regina needs OPTIONS AREXX_BIFS) */
options arexx_bifs
say upper('abc') compress(' a b c ') compress('abcabc', 'b') '[' || trim('a  ') || ']'
say find('a b c', 'b c') index('abcabc', 'c', 4) hash('A')
say c2b('A') b2c('01000010')
upper v
v = 'lower'
upper v
say v
