INCLUDE deep8.inc
