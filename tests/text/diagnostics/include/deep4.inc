INCLUDE deep5.inc
