INCLUDE deep9.inc
