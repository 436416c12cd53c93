/* NOVALUE on simple and compound symbols */
signal on novalue
a.1 = 'set'
i = 1
say a.i
j = 2
say a.j
exit
novalue: say 'novalue for' condition('D') 'at' sigl condition('C')
