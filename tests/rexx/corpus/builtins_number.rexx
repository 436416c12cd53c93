/* Number built-in functions */
say abs(-1.50) abs(3) sign(-2) sign(0) sign(0.1) max(1, 3.5, -2) min(1, 3.5, -2) max(1.50, 1)
say trunc(12.789) trunc(12.789, 2) trunc(-1.5) trunc(1, 3) trunc(1e3, 1)
say format(3.14159, 2, 2) '|' format(-1.5, 3) '|' format(1234.5, , 0) '|' format(0.5, , 0) '|' format(12.3, 4, 3)
say format(12345.73, , , 2, 2) '|' format(1.234573e4, , 3, , 0) '|' format(12.34, , , 3, 6) '|' format(0.000123, , 2)
say format(1e10) format(1.5) format('  7 ') format(-0.001, , 2)
say digits() fuzz() form()
numeric digits 4
say 1/3 digits() format(1/3, , 6)
