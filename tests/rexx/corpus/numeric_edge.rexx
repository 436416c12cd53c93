/* Long digit strings, NUMERIC DIGITS changes, numbers as strings */
long = '123456789012345678901234567890'
say long long + 0 long * 1 length(long)
say 0.000000000000000000001 + 0 '|' 1.000000000000000000001 + 0
numeric digits 30
say long + 1 '|' long * 10 '|' 2 ** 90
numeric digits 12
say 1/7 '|' 22/7 '|' 1e12 + 0 '|' 1e11 + 0
numeric digits 9
say '1e3' + 0 '|' '1E+03' * 1 '|' ' 1.5E-3 ' + 0 '|' '0E5' + 0 '|' '-.0' + 0
i = 5; say right(i*5, 4, 0) right(i + 1, 4, 0) right(-i, 4, 0)
say d2x(255) d2x(-255, 4) x2d('FF01', 4) x2d('FF01') d2x(4096, 2) d2c(-1, 2) == 'FFFF'x
say c2d('0100'x) c2d('FFFF'x, 2) c2d('FFFF'x, 1) c2d('80'x, 1) c2d('7F'x, 1) c2d('', 1)
say x2d('81', 1) x2d('81', 2) x2d('FF', 3) d2x(-128, 2) d2x(127, 2) d2x(0, 3)
