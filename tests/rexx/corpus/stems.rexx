/* Stems as arrays, DROP, stems through PROCEDURE EXPOSE */
do i = 1 to 5; sq.i = i * i; end
sq.0 = 5
total = 0
do i = 1 to sq.0; total = total + sq.i; end
say 'total' total
call show 'sq.'
say sq.6
drop sq.3
say sq.3 sq.4
list = 'a b c'
do w = 1 to words(list); name = word(list, w); seen.name = w; end
say seen.a seen.b seen.c seen.d
m. = 0
m.1.2 = 12; r = 1; c = 2
say m.r.c m.2.1
drop m.
say m.1.2
v = 'x'; drop v; say v
names = 'p q'; p = 1; q = 2; drop (names); say p q names
exit
show: procedure expose sq.
  say 'show' arg(1) sq.1 sq.5 sq.0
  sq.6 = 'added'
  return
