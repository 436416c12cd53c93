INCLUDE deep10.inc
