/* IF/THEN/ELSE and SELECT across lines */
a = 1
if a = 1 then say 'one'
if a = 2 then say 'two'; else say 'not two'
if a = 1
then
  say 'then on its own line'
else
  say 'never'
if a = 1 then if a = 2 then say 'inner'; else say 'dangling else binds inner'
if a = 1 then do
  say 'block'
  say 'block 2'
end
else do
  say 'no'
end
if a = 1 then nop; else say 'not nop'
pos = 0.8; speed = -0.2
if pos<=1 & speed<0 then
  speed = -speed
else
  speed = speed-0.2
say speed
do i = 1 to 4
  select
    when i = 1 then say 'first'
    when i = 2 then do
      say 'second'
    end
    when i = 3 then nop
    otherwise
      say 'other' i
      say 'still other'
  end
end
select; when a then say 'a is 1'; otherwise nop; end
