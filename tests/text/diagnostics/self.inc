INCLUDE self.inc
