/* Symbols, uninitialised names, compound variables */
say undefined Mixed.Case abc.def
i = 3; j = 'x'
a.i = 'three'; a.j = 'ex'; a.i.j = 'both'
say a.3 a.i a.X a.3.x a.i.j a.4
s. = 'default'; s.1 = 'one'
say s.1 s.2 s.anything s.
drop s.1; say s.1
drop s.; say s.1 s.2
k = 'i'; n.k = 'literal tail k is variable'; say n.i n.k
m..1 = 'empty part'; say m..1
say symbol('i') symbol('nothing') symbol('1abc') symbol('a b')
t = 'T'; say t.t
