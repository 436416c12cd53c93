INCLUDE deep3.inc
