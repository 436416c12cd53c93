INCLUDE deep7.inc
