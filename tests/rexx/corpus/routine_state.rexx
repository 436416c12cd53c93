/* What a routine inherits and what it gives back: NUMERIC, ADDRESS, traps, variables */
numeric digits 5
address RAYSTORM.1
call inner
say 'caller digits' digits() 'address' address() 1/3
'CALLER COMMAND'
signal on novalue
call probe
say 'back'
exit
inner:
  say 'inner digits' digits() 'address' address()
  numeric digits 12
  address RAYSTORM.2
  'INNER COMMAND'
  say 'inner now' digits() address() 1/3
  return
probe: procedure
  signal off novalue
  say 'probe sees' undefined.thing
  return
novalue: say 'novalue' condition('D'); exit
