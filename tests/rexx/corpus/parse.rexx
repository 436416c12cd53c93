/* PARSE templates */
parse value '  a  b  c ' with w1 w2
say '[' || w1 || '][' || w2 || ']'
parse value '  a  b  c ' with w1 w2 w3 w4
say '[' || w1 || '][' || w2 || '][' || w3 || '][' || w4 || ']'
parse value 'abcdef' with 3 v1 +2 v2 1 v3
say v1 v2 v3
parse value 'a,b;c' with v1 ',' v2 ';' v3
say v1 v2 v3
parse value 'hello world' with v1 'o' v2 'o' v3 '?' v4
say '[' || v1 || '][' || v2 || '][' || v3 || '][' || v4 || ']'
sep = ','
parse value 'x,y' with v1 (sep) v2
say v1 v2
parse value 'one two three four' with . second . rest
say second '/' rest
six = 6
parse value '12345678' with 2 v1 =4 v2 =(six) v3
say v1 v2 v3
parse value 'abcdef' with 4 v1 -2 v2
say v1 v2
parse upper value 'mixed Case' with v1 v2
say v1 v2
s = 'key=value'
parse var s k '=' v
say k v
parse value 'a b' with v1 v2 v3
say '[' || v3 || ']' length(v3)
parse value 'tab	sep' with v1 v2
say v1 v2
call p 'one two', 'three'
parse value 'a' with v1 1 v2 1 v3
say v1 v2 v3
parse value 'abc' with v1 +1 v2 +1 v3 +1 v4
say v1 v2 v3 '[' || v4 || ']'
a.1 = 'stem'; i = 1
parse value 'x y' with a.i b.i
say a.1 b.1
exit
p: parse arg x1 x2, y1
  say x1 '|' x2 '|' y1
  arg u1
  say u1
  return
