/* Every trapped error number the same as Regina */
signal on syntax name t1; say 1 + 'a'
t1: say rc; signal on syntax name t2; say left('a', -1)
t2: say rc; signal on syntax name t3; say left()
t3: say rc; signal on syntax name t4; say 1 / 0
t4: say rc; signal on syntax name t5; if 2 then nop
t5: say rc; signal on syntax name t6; signal nowhere
t6: say rc; signal on syntax name t7; say substr('abc', 0)
t7: say rc; signal on syntax name t8; numeric digits 0
t8: say rc; signal on syntax name t9; leave
t9: say rc; signal on syntax name t10; do -1; end
t10: say rc; signal on syntax name t11; say 2 ** 0.5
t11: say rc; signal on syntax name t12; call t13
t12: say rc; signal on syntax name t14; x = f()
t14: say rc; signal on syntax name t15; say x2d('xyz')
t15: say rc; signal on syntax name t16; say abs('a')
t16: say rc; signal on syntax name t17; numeric fuzz 9
t17: say rc; signal on syntax name t18; say datatype('a', 'Q')
t18: say rc
exit
t13: procedure; procedure
f: return
