/* SIGNAL, SIGNAL VALUE, SIGNAL ON SYNTAX/NOVALUE, CONDITION, SIGL, RC */
signal start
say 'skipped'
start: say 'started'
signal value 'NEXT'
say 'skipped too'
next:
signal on syntax
x = 1 + 'a'
say 'not reached'
syntax:
say 'syntax trapped rc' rc 'at line' sigl condition('C') condition('I') condition('S')
signal on syntax name second
y = 'abc' * 2
second:
say 'second trap rc' rc
signal on novalue
z = nosuchvariable
say 'not reached'
novalue:
say 'novalue' condition('D') 'line' sigl
signal off novalue
say 'now' nosuch
do i = 1 to 10
  if i = 3 then signal out
end
out: say 'left loop at' i
call on error name handler
'BAD'
say 'after call on error'
signal on syntax name inproc
call proc
exit
proc: procedure
  q = 1 / 0
  return
inproc: say 'trapped from procedure rc' rc
exit
handler: say 'handler'; return
