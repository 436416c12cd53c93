/* CALL, functions, PROCEDURE EXPOSE, RESULT, ARG, recursion */
g = 'global'
call plain 1, 2
say 'result' result
say double(21) double(double(2))
call noreturn
say 'result after noreturn:' result
say fact(10) fact(20)
call args 'a', , 'c'
call args
call args ,
call exposer
say 'after exposer' g h.1 hidden
lst = 'v1 v2'; v1 = 'one'; v2 = 'two'
call indirect
say v1 v2
say 'sigl is' sigl
call plain 3, 4
exit 0

plain: say 'plain' arg(1) arg(2) g
  return arg(1) + arg(2)

double: procedure
  parse arg n
  return n * 2

noreturn:
  return

fact: procedure
  arg n
  if n <= 1 then return 1
  return n * fact(n - 1)

args: procedure
  say 'args' arg() '[' || arg(1) || ']' arg(2, 'e') arg(2, 'o') arg(3, 'E')
  return

exposer: procedure expose g h.
  g = 'changed'; h.1 = 'stem'; hidden = 'no'
  call inner
  return
inner: procedure expose g
  say 'inner sees' g hidden
  return

indirect: procedure expose (lst)
  v1 = 'ONE'; v2 = 'TWO'
  return
