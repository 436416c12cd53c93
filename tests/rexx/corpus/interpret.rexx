/* INTERPRET */
interpret 'say 1 + 1'
cmd = 'x = 5; y = x * 2'
interpret cmd
say x y
do i = 1 to 3
  interpret 'if i = 2 then say "two"'
end
interpret 'do j = 1 to 2; say "j" j; end'
op = '+'
interpret 'r = 3' op '4'
say r
do i = 1 to 5
  interpret 'if i = 3 then leave'
  say 'before leave' i
end
call f
exit
f: interpret 'return'
