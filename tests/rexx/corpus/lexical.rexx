/* Lexical structure: clauses, comments, strings, continuation */
say 'single' "double" 'it''s' "say ""hi"""   /* doubled quotes */
say 'a'/**/'b' 'a' /* nested /* comment */ here */ 'b'
a = 1; b = 2; say a b; say a||b
say '41 42'x '0100 0001'b '7'x 'abc'
say 'one',
    'two',   /* a continuation comment */
    'three'
x.1 = 'tail'; say x.1 x.2
say length('') length("") ''x
say 1e3 1E+3 .5 5. 1.5e-2 "1e3" + 0
say 'end'; ; ; say 'after empty clauses'
say "tab	inside"
