INCLUDE deep4.inc
