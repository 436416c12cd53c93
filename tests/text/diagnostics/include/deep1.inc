INCLUDE deep2.inc
