# Writes a REXX program of random arithmetic (each operation in its own SIGNAL ON SYNTAX
# frame) for the oracle comparison: python3 gen_arith.py SEED > arith_randomN.rexx.
# arith_random1.rexx and arith_random2.rexx were made with seeds 1 and 2. Powers use exact
# cases only, and % and // small divisors, where Regina's results are well defined.
import random, sys
random.seed(int(sys.argv[1]))
ops = ['+','-','*','/','%','//','**']
def num():
    k = random.random()
    if k < 0.3: return str(random.randint(-1000, 1000))
    if k < 0.6:
        d = ''.join(random.choice('0123456789') for _ in range(random.randint(1,14)))
        p = random.randint(0, len(d))
        s = d[:p] + '.' + d[p:]
        if s.endswith('.'): s=s[:-1]
        if s.startswith('.'): s='0'+s
        return ('-' if random.random()<0.3 else '') + s
    m = random.choice(['1','2.5','9.99','123','0.001','7'])
    return m + 'E' + str(random.randint(-15, 15))
print('/* */')
for digits in [9, 5, 3, 12, 20]:
    print('numeric digits', digits)
    for form in ['scientific','engineering']:
        print('numeric form', form)
        for i in range(60):
            a, b = num(), num()
            op = random.choice(ops)
            if op == '**':
                a = random.choice(['2','3','-2','10','7','1E3','0.5'])
                b = str(random.randint(-4, 6))
            if op in ('/','%','//') and float(b.replace('E','e')) == 0: b = '3'
            if op in ('%','//'):
                # keep integer-division results within digits
                a = str(random.randint(-99999, 99999))
                b = random.choice(['7','-3','0.3','2.5','1E2','-0.07','13'])
            print("signal on syntax; call t '%s', '%s', '%s'" % (a, op, b))
print('exit')
print("t: parse arg a, op, b; interpret 'r = a' op 'b'; say a op b '=' r; return")
print("syntax: say 'error' rc; return")
