/* FORMAT, TRUNC and friends on many shapes of number */
say '[' || format(3) || ']' '[' || format(1.73, 4, 0) || ']' '[' || format(1.73, 4, 3) || ']' '[' || format(-0.1, 4, 1) || ']'
say '[' || format(0.000, 4, 1) || ']' '[' || format(12.3456, , 2) || ']' '[' || format(99.995, , 2) || ']' '[' || format(-99.995, 4, 1) || ']'
say '[' || format(12345.73, , , 2, 2) || ']' '[' || format(12345.73, , 3, , 0) || ']' '[' || format(1.2345E-7, , 4) || ']'
say '[' || format(0.000001, , , , 3) || ']' '[' || format(1234567, , , , 5) || ']' '[' || format(1E10, , 0) || ']'
say '[' || format(123.456, , 1, 3) || ']' '[' || format(1e-20, , , 4) || ']' '[' || format(5, , , , 0) || ']'
say '[' || format(0.5, , 0) || ']' '[' || format(1.5, , 0) || ']' '[' || format(-2.5, , 0) || ']' '[' || format(0.05, , 1) || ']'
say trunc(3.99) trunc(-3.99) trunc(3.99, 1) trunc(1E5, 2) trunc('  4.5  ') trunc(0) trunc(0.4)
numeric digits 4
say format(123456) format(1.23456, , 3) trunc(12.345, 1)
