INCLUDE deep11.inc
