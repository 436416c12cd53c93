INCLUDE deep6.inc
