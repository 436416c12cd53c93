/* A run-time error ends the program: the oracle and we must agree on where and which */
say 'before'
x = 'abc'
say x + 1
say 'never'
