#!/usr/bin/env python3
"""The Gauss-Markov covariance of (dV, dS) under C(t) = R_y(w t), per block
axis, as printed by src/model/noise/gauss_markov.rs (COS_COS, SIN_SIN, COS_SIN).

Run: python3 -m venv /tmp/gmvenv && /tmp/gmvenv/bin/pip install sympy &&
/tmp/gmvenv/bin/python derivations/09-noise-gm-sympy.py   (about 45 s; writes
/tmp/gm/forms.pkl and prints the three tables in rotmod syntax, A = axis).
The integrals are exact: sums of t^m exp((k i w + j a) t), a = 1/tau, integrated
term by term; real part; each coefficient by partial fractions in x = w tau,
1/(1 + x^2)^k written L^k (the canonical form of derivations/09-noise.md)."""
import os, pickle, sys
from collections import defaultdict
import sympy as sp
os.makedirs("/tmp/gm", exist_ok=True)
T,w,a,tau,x = sp.symbols('T w a tau x', positive=True)
E,L = sp.symbols('E L')
TRIG = {k: sp.symbols(f'C{k} S{k}') for k in range(1,4)}
I = sp.I
X = sp.Symbol('X')  # integration variable placeholder
# an "exp-poly": dict {(k1,k2): poly in X}, meaning sum poly(X)*exp((k1*I*w + k2*a)*X)
def lam(k): return k[0]*I*w + k[1]*a
def mul(A,B):
    out = defaultdict(lambda: sp.Integer(0))
    for ka,pa in A.items():
        for kb,pb in B.items():
            out[(ka[0]+kb[0], ka[1]+kb[1])] += sp.expand(pa*pb)
    return dict(out)
def integ(A, upper):
    """int_0^upper of A dX, upper a symbol (returns exp-poly in upper's variable if upper==X) """
    out = defaultdict(lambda: sp.Integer(0))
    for k,p in A.items():
        p = sp.Poly(sp.expand(p), X)
        l = lam(k)
        for (m,), c in p.terms():
            if k == (0,0):
                out[k] += c*X**(m+1)/(m+1)
            else:
                s = sum((-1)**j*sp.factorial(m)/sp.factorial(m-j)*X**(m-j)/l**(j+1) for j in range(m+1))
                out[k] += c*s
                out[(0,0)] += -c*(-1)**m*sp.factorial(m)/l**(m+1)
    return dict(out)
def at(A, val):
    return {k: sp.expand(p.subs(X, val)) for k,p in A.items()}
cosx = {(1,0): sp.Rational(1,2), (-1,0): sp.Rational(1,2)}
sinx = {(1,0): 1/(2*I), (-1,0): -1/(2*I)}
onex = {(0,0): sp.Integer(1)}
W = {'V': {(0,0): sp.Integer(1)}, 'S': {(0,0): T - X}}
def J(F, G):
    inner = integ(mul(G, {(0,1): sp.Integer(1)}), X)   # int_0^t G(s) e^{a s} ds, as fn of X=t
    outer = integ(mul(mul(F, {(0,-1): sp.Integer(1)}), inner), X)
    return at(outer, T)
def realform(R):
    total = 0
    for k, c in R.items():
        c = sp.together(sp.expand(c))
        n, d = sp.fraction(c)
        dc = d.subs(I, -I)
        n = sp.expand(n*dc); d = sp.expand(d*dc)
        assert not d.has(I)
        nre = n.subs(I, 0); nim = sp.expand((n - nre)/I)
        assert not nim.has(I)
        k1, k2 = k
        ex = E**(-k2)
        if k1 == 0: cc, ss = 1, 0
        else:
            cc, ss = TRIG[abs(k1)]; ss = ss if k1 > 0 else -ss
        total += ex*(nre*cc - nim*ss)/d
    return total
def canon(expr):
    expr = sp.expand(expr.subs(a, 1/tau))
    d = sp.collect(expr, [E] + [v for k in TRIG for v in TRIG[k]], evaluate=False)
    terms = []
    for mono, coef in d.items():
        c = sp.together(coef.subs(w, x/tau))
        c = sp.apart(sp.factor(c), x)
        c = sp.expand(c)
        parts = []
        for term in sp.Add.make_args(c):
            n, d = sp.fraction(sp.together(term))
            dp = sp.Poly(d, x); k = 0
            while True:
                q, r = sp.div(dp, sp.Poly(x**2+1, x))
                if r.is_zero and q.degree() >= 0 and dp.degree() >= 2:
                    dp = q; k += 1
                else:
                    break
            parts.append(n*L**k/dp.as_expr())
        c = sp.expand(sum(parts))
        assert not any(sp.Poly(sp.fraction(sp.together(t_))[1], x).degree() >= 2 and sp.rem(sp.Poly(sp.fraction(sp.together(t_))[1], x), sp.Poly(x**2+1,x)).is_zero for t_ in sp.Add.make_args(c))
        c = sp.expand(c.subs(x, w*tau))
        terms.append(mono*c)
    return sp.expand(sum(terms))
f = {'c': cosx, 's': sinx}
out = {}
for name in ['cc','ss','cs']:
    fa, fb = f[name[0]], f[name[1]]
    for p in 'VS':
        for q in 'VS':
            Ft = mul(W[p], fa); Gs = mul(W[q], fb)
            R = J(Ft, Gs)
            R2 = J(Gs, Ft)
            tot = defaultdict(lambda: sp.Integer(0))
            for RR in (R, R2):
                for k,v in RR.items(): tot[k] += v
            r = canon(realform(dict(tot)))
            out[(name,p,q)] = r
            print(name,p,q, len(sp.Add.make_args(r)), file=sys.stderr)
pickle.dump(out, open('/tmp/gm/forms.pkl','wb'))
def rot(e):
    sub = {}
    for k,(c,s) in TRIG.items():
        m = '' if k==1 else f'{k}*'
        sub[c] = sp.Symbol(f'cos({m}w*T)'); sub[s] = sp.Symbol(f'sin({m}w*T)')
    sub[E] = sp.Symbol('E_A'); sub[L] = sp.Symbol('L_A'); sub[tau]=sp.Symbol('tau_A')
    return str(e.subs(sub)).replace('**','^')
for k, v in out.items():
    print(k, ':', rot(v))
print("=====")
for name in ['cc','ss','cs']:
    print(f"    // {name}")
    print("    [")
    for p in 'VS':
        row = ", ".join(f'"{rot(out[(name,p,q)])}"' for q in 'VS')
        print(f"        [{row}],")
    print("    ],")
