"""An independent SymPy re-check of rotmod's derivation and verdicts.

rotmod (`rotmod export --format sympy`) writes DATA above this text: the
entries it derives for dV(T) = M*A_P + b and dS(T) likewise, in each variant,
and every claim of the paper with its verdict record. Below, the model of the
paper is built again from its definitions, in SymPy, without rotmod's code:

    C (12)       rotation by phi = w*t about Y, instrument to platform frame
    C~ (14)      back to the instrument frame with the measured angle
                 phi~ = phi + dphi (9); to first order in dphi, (15)-(16)
    K1, K2, K0   scale factors, non-orthogonality angles, biases (4)
    dA_P (17)    C~ (K1 + K2) C A_P + C~ K0, the paper's model
    complete     C~ (I + K1 + K2) C A_P + C~ K0 - A_P

and what rotmod states is checked against it by differentiation:

  * each entry at any T: V(0) = S(0) = 0, dV/dT = dA_P, dS/dT = V (with the
    antiderivative convention: no constant term instead of a zero start);
  * each entry at whole periods equals the any-T entry at T = 2*pi*n/w;
  * each entry first order in dphi equals the exact entry truncated to first
    order in dphi (cos dphi -> 1, sin dphi -> dphi, dphi^2 dropped);
  * each claim: rotmod's derived value is the model's, rotmod's `difference`
    is derived - printed (the unknowns replaced by the `solved` values), each
    solved value is borne out by the terms it multiplies, and the claim
    holds under the convention rotmod names (`holds_under`);
  * each shipped scheme with a schedule (DATA["schedules"]): C(t) rebuilt
    per segment from its stages, the error of (17) integrated exactly over
    one cycle, T_c and every entry of M and b of dV(T_c), dS(T_c) compared
    with rotmod's (see "schedules" below).

Expressions are compared exactly: cos and sin become exponentials, so that
e^(i*w*T) and e^(i*dphi) are two new symbols and an expression is a Laurent
polynomial in them, zero if and only if its expansion is 0.

One line per failure, `note:` lines for what is not a failure, and last
`N passed, M failed`; the exit status is 1 when a check fails.
"""

import re
import sys
import time

try:
    import sympy as sp
    from sympy.parsing.sympy_parser import (
        convert_xor,
        parse_expr,
        standard_transformations,
    )
except ImportError:
    sys.exit("error: this script needs SymPy (pip install sympy)")

if "DATA" not in globals():  # the checker run on its own: DATA from a file
    import json

    with open(sys.argv[1]) as f:
        DATA = json.load(f)

STARTED = time.time()

# ---------------------------------------------------------------- symbols

AXES = "xyz"
w = sp.Symbol("w", positive=True)  # platform rate omega
T = sp.Symbol("T", positive=True)  # operating time (t in signals)
t = sp.Symbol("t", positive=True)  # integration variable
n = sp.Symbol("n", integer=True, positive=True)  # whole periods
# The names rotmod declares (its model's vocabulary, DATA["symbols"]): the
# ones an exported expression may use. The model below is this script's
# own; a name it takes that rotmod does not declare is an error here.
DECLARED = {name: sp.Symbol(name, real=True) for name in DATA["symbols"]}


def declared(name):
    if name not in DECLARED:
        raise KeyError(f"the script's model uses `{name}`, which rotmod does not declare")
    return DECLARED[name]


dphi = declared("dphi")  # angle-sensor error
D0 = [declared("D0" + a) for a in AXES]  # biases
D1 = [declared("D1" + a) for a in AXES]  # scale factors
ALPHA = {
    (i, j): declared(f"alpha_{AXES[i]}{AXES[j]}")
    for i in range(3)
    for j in range(3)
    if i != j
}
ACC = [declared("a_" + a) for a in AXES]  # A_P
# The Schuler loop's (DATA["navigation"]): its rate and resonance factors,
# Q_m = 1/(m^2 w^2 - w_s^2), symbols of rotmod's forms, not of its vocabulary.
W_S = sp.Symbol("w_s", positive=True)
RESONANCE = {m: sp.Symbol(f"Q_{m}", real=True) for m in range(1, 5)}
NAMES = {"w": w, "T": T, "w_s": W_S, **{str(q): q for q in RESONANCE.values()}, **DECLARED}
UNKNOWN = "U_"  # `?name` of rotmod is the symbol U_name here
X, Y = sp.symbols("X Y")  # e^(i*w*T), e^(i*dphi)

# ---------------------------------------------------------------- the model


def convention_key(c):
    c = c or {}
    return (
        bool(c.get("reversed_rotation")),
        bool(c.get("negated_angle_error")),
        bool(c.get("indefinite_integrals")),
    )


PAPER_CONVENTION = (False, False, False)
# The conventions rotmod tries when a claim differs: each of the three on or off.
CONVENTIONS = [(r, a, i) for r in (False, True) for a in (False, True) for i in (False, True)]


def trunc1(e):
    """First order in dphi: e(0) + e'(0)*dphi."""
    return sp.expand(e.subs(dphi, 0) + dphi * sp.diff(e, dphi).subs(dphi, 0))


def rotations(conv):
    """C (12) and C~ (14), exact, as functions of T (standing for t)."""
    reversed_rotation, negated, _ = conv
    phi = (-1 if reversed_rotation else 1) * w * T  # (10)
    phi_m = phi + (-1 if negated else 1) * dphi  # (9)
    c = sp.Matrix(
        [[sp.cos(phi), 0, sp.sin(phi)], [0, 1, 0], [-sp.sin(phi), 0, sp.cos(phi)]]
    )
    ct = sp.Matrix(
        [
            [sp.cos(phi_m), 0, -sp.sin(phi_m)],
            [0, 1, 0],
            [sp.sin(phi_m), 0, sp.cos(phi_m)],
        ]
    )
    return c, ct


def d_matrix(conv=PAPER_CONVENTION):
    """D (16), with the platform angle phi of the convention."""
    phi = (-1 if conv[0] else 1) * w * T
    s, c = dphi * sp.sin(phi), dphi * sp.cos(phi)
    return sp.Matrix([[s, 0, c], [0, 0, 0], [-c, 0, s]])


def c_tilde(angle, conv):
    """C~: exact (14), or first order in dphi (15), C^T - D (C^T + D when
    the angle error enters with the opposite sign)."""
    c, ct = rotations(conv)
    if angle == "exact":
        return ct
    if angle == "first-order":
        return c.T + (1 if conv[1] else -1) * d_matrix(conv)
    raise ValueError(f"unknown treatment of dphi {angle!r}")


K1 = sp.diag(*D1)
K2 = sp.Matrix(3, 3, lambda i, j: ALPHA.get((i, j), 0))
K0 = sp.Matrix(D0)
A_P = sp.Matrix(ACC)


def sensor_error(force):
    """dA_B (4): the accelerometers' error for the specific force `force` in
    the block frame, K1 f + K2 f + K0. The one place the sensor's model is
    written: the five dA_P below (the platform's, the paper's and the
    complete resolved ones, the static one, a schedule's segment) all take
    it from here, so a family of the specific force is its matrix and its
    term here."""
    return (K1 + K2) * force + K0


def platform_error(conv):
    """dA_O (13)."""
    c = rotations(conv)[0]
    return sensor_error(c * A_P)


_ACCEL = {}


def acceleration_error(model, angle, conv):
    """dA_P(T): (17), or the complete model."""
    key = (model, angle, conv)
    if key not in _ACCEL:
        c = rotations(conv)[0]
        ct = c_tilde(angle, conv)
        if model == "paper":
            da = ct * sensor_error(c * A_P)
        elif model == "complete":
            # The measured force is the true one plus the sensor's error.
            da = ct * (c * A_P + sensor_error(c * A_P)) - A_P
        else:
            raise ValueError(f"unknown model {model!r}")
        _ACCEL[key] = [sp.expand(x) for x in da]
    return _ACCEL[key]


def static_error():
    """dA_B (4) of the static INS."""
    return [sp.expand(x) for x in sensor_error(A_P)]


def split(vector):
    """(M, b): the coefficient of a_j in entry i, and the part free of A_P."""
    zero = {a: 0 for a in ACC}
    m = [[sp.expand(vector[i]).coeff(ACC[j]) for j in range(3)] for i in range(3)]
    b = [sp.expand(vector[i].subs(zero)) for i in range(3)]
    for i in range(3):  # linear in A_P
        assert canon(sum(m[i][j] * ACC[j] for j in range(3)) + b[i] - vector[i]) == 0
    return m, b


# ---------------------------------------------------------------- exact comparison


def _exponential(arg):
    """e^(i*arg) for arg = k*w*T + m*dphi, k and m integers: X^k * Y^m."""
    a = sp.expand(arg)
    k = sp.expand(sp.diff(a, T) / w)
    m = sp.diff(a, dphi)
    if not (k.is_Integer and m.is_Integer) or sp.expand(a - k * w * T - m * dphi) != 0:
        raise ValueError(f"trigonometric argument {arg} is not k*w*T + m*dphi")
    return X ** int(k) * Y ** int(m)


def canon(e):
    """A canonical form: cos, sin as exponentials, a Laurent polynomial in X, Y."""
    e = sp.sympify(e)
    e = e.replace(sp.cos, lambda a: (_exponential(a) + 1 / _exponential(a)) / 2)
    e = e.replace(sp.sin, lambda a: (_exponential(a) - 1 / _exponential(a)) / (2 * sp.I))
    return sp.expand(e)


def show(e, limit=400):
    text = str(sp.expand(sp.expand_trig(e))).replace("**", "^")
    return text if len(text) <= limit else text[:limit] + " ..."


def equal(a, b, what="they"):
    """None when a == b exactly, else the difference in words."""
    d = a - b
    if isinstance(d, sp.MatrixBase):
        for (i, j), x in sorted(d.todok().items()):
            if canon(x) != 0:
                return f"{what} differ in [{AXES[i]}{AXES[j]}] by {show(x)}"
        return None
    if canon(d) == 0:
        return None
    return f"{what} differ by {show(d)}"


def constant_part(e):
    """The terms free of T and of e^(i*w*T)."""
    return sum(
        (x for x in sp.Add.make_args(canon(e)) if not x.has(T) and not x.has(X)),
        sp.Integer(0),
    )


def at_whole_periods(e):
    return sp.expand(e.subs(T, 2 * sp.pi * n / w))


# ---------------------------------------------------------------- parsing rotmod

_TRANSFORMS = standard_transformations + (convert_xor,)


def parse(text):
    """rotmod's expression syntax: `^` power, `?name` unknowns."""
    if text is None:
        return None
    source = re.sub(r"\?([A-Za-z_]\w*)", UNKNOWN + r"\1", str(text))
    local = dict(NAMES)
    for name in re.findall(UNKNOWN + r"\w+", source):
        local[name] = sp.Symbol(name)
    e = parse_expr(source, local_dict=local, transformations=_TRANSFORMS)
    stray = e.free_symbols - set(local.values())
    if stray:
        raise ValueError(f"unknown names {sorted(map(str, stray))} in `{text}`")
    return sp.expand(e)


def unknowns(e):
    return {s for s in e.free_symbols if s.name.startswith(UNKNOWN)}


# ---------------------------------------------------------------- bookkeeping


class Checks:
    def __init__(self):
        self.passed = 0
        self.failed = 0
        self.notes = []

    def run(self, label, check):
        """`check()` returns None when it passes, or what is wrong."""
        try:
            problem = check()
        except Exception as e:  # a check that cannot run fails
            problem = f"{type(e).__name__}: {e}"
        if problem is None:
            self.passed += 1
        else:
            self.failed += 1
            print(f"FAIL {label}: {problem}", flush=True)

    def guard(self, label, step):
        """Runs `step()`, not a check itself: an exception is a failure."""
        try:
            return step()
        except Exception as e:
            self.failed += 1
            print(f"FAIL {label}: {type(e).__name__}: {e}", flush=True)
            return None

    def note(self, text):
        self.notes.append(text)


CHECKS = Checks()

CHANGES = [
    "reversed rotation",
    "negated dphi",
    "antiderivatives without constants",
]


def under(conv):
    changed = [c for c, on in zip(CHANGES, conv) if on]
    return "under " + (" and ".join(changed) if changed else "the paper's conventions")


def variant_label(model, angle, periods, conv):
    words = [model, angle, "any T" if periods == "any" else "whole periods"]
    if conv != PAPER_CONVENTION:
        words.append(under(conv))
    return ", ".join(words)


# ---------------------------------------------------------------- the model itself


def check_model():
    c, ct = rotations(PAPER_CONVENTION)
    CHECKS.run(
        "model: C (12) is a rotation, C*C^T = I",
        lambda: equal(c * c.T, sp.eye(3), "C*C^T and I"),
    )
    CHECKS.run(
        "model: C~ (14) undoes C without angle error, C~*C = I at dphi = 0",
        lambda: equal((ct * c).subs(dphi, 0), sp.eye(3), "C~*C and I"),
    )
    for conv in [(False, False, False), (True, False, False), (False, True, False), (True, True, False)]:
        c, ct = rotations(conv)
        CHECKS.run(
            f"model: C~ (15)-(16) is C~ (14) to first order in dphi {under(conv)}",
            lambda conv=conv, ct=ct: equal(
                c_tilde("first-order", conv), ct.applyfunc(trunc1), "(15) and trunc(14)"
            ),
        )
        if conv != PAPER_CONVENTION:
            CHECKS.run(
                f"model: C~*C = I at dphi = 0 {under(conv)}",
                lambda c=c, ct=ct: equal((ct * c).subs(dphi, 0), sp.eye(3), "C~*C and I"),
            )


for_matrix = [(i, j) for i in range(3) for j in range(3)]


def entries(table):
    """[(name, dV expr, dS expr)] for M[ij] and b[i] of one derivation."""
    out = []
    for i, j in for_matrix:
        name = f"M[{AXES[i]}{AXES[j]}]"
        out.append((name, table["dV"]["M"][i][j], table["dS"]["M"][i][j]))
    for i in range(3):
        out.append((f"b[{AXES[i]}]", table["dV"]["b"][i], table["dS"]["b"][i]))
    return out


def load_derivations():
    """The derived entries by variant; one that does not parse is a failure
    (and NaN, so that its checks fail too)."""
    tables = {}
    for d in DATA["derivations"]:
        v = d["variant"]
        key = (v["model"], v["angle"], v["periods"], convention_key(v.get("convention")))

        def entry(text, name):
            value = CHECKS.guard(f"derive ({variant_label(*key)}) {name}", lambda: parse(text))
            return sp.nan if value is None else value

        tables[key] = {
            q: {
                "M": [
                    [entry(x, f"{q}.M[{AXES[i]}{AXES[j]}]") for j, x in enumerate(row)]
                    for i, row in enumerate(d[q]["multiplicative"])
                ],
                "b": [entry(x, f"{q}.b[{AXES[i]}]") for i, x in enumerate(d[q]["bias"])],
            }
            for q in ("dV", "dS")
        }
    return tables


def check_any_t(key, table):
    model, angle, _, conv = key
    label = variant_label(*key)
    a_m, a_b = split(acceleration_error(model, angle, conv))
    indefinite = conv[2]
    integrand = {}
    for i, j in for_matrix:
        integrand[f"M[{AXES[i]}{AXES[j]}]"] = a_m[i][j]
    for i in range(3):
        integrand[f"b[{AXES[i]}]"] = a_b[i]
    for name, v, s in entries(table):
        for q, value, derivative_of, rhs in (
            ("dV", v, "dA_P", integrand[name]),
            ("dS", s, "dV", v),
        ):
            subject = f"derive ({label}) {q}.{name}"
            if indefinite:
                CHECKS.run(
                    f"{subject}: no constant term",
                    lambda value=value: equal(constant_part(value), 0, "the constant term and 0"),
                )
            else:
                CHECKS.run(
                    f"{subject}: {q}(0) = 0",
                    lambda value=value: equal(value.subs(T, 0), 0, "the value at T = 0 and 0"),
                )
            CHECKS.run(
                f"{subject}: d/dT {q} = {derivative_of}",
                lambda value=value, rhs=rhs: equal(
                    sp.diff(value, T), rhs, f"d/dT and {derivative_of}"
                ),
            )


def check_whole(key, table, tables):
    model, angle, _, conv = key
    label = variant_label(*key)
    anyt = tables.get((model, angle, "any", conv))
    if anyt is None:
        CHECKS.run(f"derive ({label})", lambda: "no any-T derivation to compare with")
        return
    for (name, v, s), (_, va, sa) in zip(entries(table), entries(anyt)):
        for q, whole, general in (("dV", v, va), ("dS", s, sa)):
            CHECKS.run(
                f"derive ({label}) {q}.{name}: equals the any-T form at T = 2*pi*n/w",
                lambda whole=whole, general=general: equal(
                    at_whole_periods(whole), at_whole_periods(general), "the two"
                ),
            )


def check_first_order(key, table, tables):
    model, _, periods, conv = key
    exact = tables.get((model, "exact", periods, conv))
    if exact is None:
        return
    label = variant_label(*key)
    for (name, v, s), (_, ve, se) in zip(entries(table), entries(exact)):
        for q, first, full in (("dV", v, ve), ("dS", s, se)):
            CHECKS.run(
                f"derive ({label}) {q}.{name}: equals the exact form to first order in dphi",
                lambda first=first, full=full: equal(first, trunc1(full), "the two"),
            )


# ---------------------------------------------------------------- claims

TARGET = re.compile(
    r"(static\.)?(dA_O|dA|dV|dS|Ct|C|D|K1|K2|K0|A)(?:\.(M|b))?\[([xyz]{1,2})\]('*)"
)


class NotBuilt(Exception):
    """A target the script does not build itself."""


def ideal_case(e):
    """alpha_ij = 0 and dphi = 0 (25)-(26)."""
    return sp.expand(e.subs({**{a: 0 for a in ALPHA.values()}, dphi: 0}))


def integral(f, times):
    """int(f), int2(f): integrals from 0 of f(t), f written in T."""
    g = f.subs(T, t)
    for _ in range(times):
        g = sp.integrate(g, (t, 0, T)).subs(T, t)
    return sp.expand(g.subs(t, T))


def target_value(target, assume, conv, tables):
    """What the model gives for a claim target, under a convention."""
    model, angle, periods = assume["model"], assume["angle"], assume["periods"]
    m = re.fullmatch(r"(int2?)\((.*)\)", target.strip())
    if m:
        value = integral(parse(m.group(2)), 2 if m.group(1) == "int2" else 1)
    else:
        m = TARGET.fullmatch(target.strip())
        if not m:
            raise ValueError(f"unknown target `{target}`")
        statics, name, part, index, primes = m.groups()
        ix = [AXES.index(c) for c in index]
        if name in ("dA", "dV", "dS"):
            quantity = ("dA", "dV", "dS").index(name)
            if statics:
                vector = static_error()  # (5)-(6): integrals from 0
                for _ in range(quantity):
                    vector = [sp.expand(sp.integrate(x.subs(T, t), (t, 0, T))) for x in vector]
                mm, bb = split(vector)
            elif quantity == 0:
                vector = acceleration_error(model, angle, conv)
                mm, bb = split(vector)
            else:
                table = tables.get((model, angle, periods, conv))
                if table is None:
                    raise NotBuilt(f"no derivation for {variant_label(model, angle, periods, conv)}")
                mm, bb = table[name]["M"], table[name]["b"]
                vector = [sum(mm[i][j] * ACC[j] for j in range(3)) + bb[i] for i in range(3)]
            if part == "M":
                value = mm[ix[0]][ix[1]]
            elif part == "b":
                value = bb[ix[0]]
            else:
                value = vector[ix[0]]
        else:
            if statics or part or primes:
                raise ValueError(f"unknown target `{target}`")
            c, ct = rotations(conv)
            if name == "dA_O":
                value = platform_error(conv)[ix[0]]
            elif name == "C":
                value = c[ix[0], ix[1]]
            elif name == "Ct":
                value = c_tilde(angle, conv)[ix[0], ix[1]]
            elif name == "D":  # what (15) makes of it: C^T - C~ to first order
                value = (c.T - ct.applyfunc(trunc1))[ix[0], ix[1]]
            elif name == "K1":
                value = K1[ix[0], ix[1]]
            elif name == "K2":
                value = K2[ix[0], ix[1]]
            elif name == "K0":
                value = K0[ix[0]]
            else:
                value = A_P[ix[0]]
        for _ in primes:
            value = sp.diff(value, T)
    value = sp.expand(value)
    return ideal_case(value) if assume.get("ideal") else value


def by_acceleration(e):
    """The terms of e grouped by their powers of a_x, a_y, a_z."""
    groups = {}
    for term in sp.Add.make_args(sp.expand(e)):
        powers = term.as_powers_dict()
        key = tuple(powers.get(a, 0) for a in ACC)
        groups[key] = groups.get(key, 0) + term
    return groups


def solved_value_problem(derived, printed, values, u):
    """None when the solved value of u is borne out by the terms it multiplies.

    The difference derived - printed (the other unknowns replaced) is split by
    powers of a_x, a_y, a_z; in the group of u it is c0 + c1*u. The value is
    borne out when c0 + c1*u = 0 there, or, for a number, when it makes at
    least as many terms of c1*u vanish as any other number would.
    """
    others = {v: x for v, x in values.items() if v != u}
    x = values[u]
    diff = canon(derived - printed.subs(others))
    groups = [g for g in by_acceleration(diff).values() if g.has(u)]
    if not groups:
        return f"{u.name[len(UNKNOWN):]} does not occur in derived - printed"
    for g in groups:
        c1, c0 = sp.expand(g.coeff(u)), sp.expand(g.subs(u, 0))
        if sp.expand(g - c0 - c1 * u) != 0:
            return f"{u.name[len(UNKNOWN):]} does not enter linearly"
        if canon(c0 + c1 * x) == 0:
            continue
        if not x.is_number:
            return f"{u.name[len(UNKNOWN):]} = {x} leaves {show(c0 + c1 * x)} in its terms"
        k1, k0 = c1.as_coefficients_dict(), c0.as_coefficients_dict()
        votes = {}
        for mono, k in k1.items():
            value = -k0.get(mono, 0) / k
            votes[value] = votes.get(value, 0) + 1
        best = max(votes.values())
        mine = votes.get(x, 0)
        name = u.name[len(UNKNOWN):]
        if mine < best or mine == 0:
            alt = [str(v) for v, c in votes.items() if c == best]
            return (
                f"{name} = {x} makes {mine} of {len(k1)} of its terms agree, "
                f"{' or '.join(alt)} would make {best}"
            )
        ties = [str(v) for v, c in votes.items() if c == best and v != x]
        if ties:
            return ("tie", f"{name} = {x} makes {mine} of {len(k1)} of its terms agree, "
                    f"and so would {name} = {' or '.join(ties)}")
    return None


def check_claim(record, tables):
    subject = f"claim ({record.get('equation')}) {record.get('entry')}"
    target, printed_text = record.get("target"), record.get("printed")
    if target is None or printed_text is None:
        CHECKS.note(f"{subject}: nothing printed to check (verdict {record.get('verdict')})")
        return
    assume = record["assume"]
    printed = parse(printed_text)
    solved = dict(record.get("solved") or {})
    filled = record.get("filled_in")
    if isinstance(filled, dict):
        solved.update(filled)
    values = {sp.Symbol(UNKNOWN + k): parse(v) for k, v in solved.items()}
    state = {}

    def derived():
        try:
            state["derived"] = target_value(target, assume, PAPER_CONVENTION, tables)
        except NotBuilt as e:  # rotmod's own value, still checked below
            CHECKS.note(f"{subject}: {e}; rotmod's derived value used")
            state["derived"] = parse(record["derived"])
            return None
        if record.get("derived") is None:
            return None
        return equal(state["derived"], parse(record["derived"]), "the model's value and rotmod's")

    CHECKS.run(f"{subject}: derived value", derived)
    if "derived" not in state:
        return
    value = state["derived"]
    substituted = sp.expand(printed.subs(values))
    left = unknowns(substituted)
    difference = record.get("difference")
    if left and difference is None:
        names = ", ".join(sorted(s.name[len(UNKNOWN):] for s in left))
        CHECKS.note(f"{subject}: {names} not solved and no difference stated")
    else:
        stated = parse(difference) if difference is not None else sp.Integer(0)
        CHECKS.run(
            f"{subject}: difference",
            lambda: equal(
                value - substituted,
                stated,
                f"derived - printed and the stated difference `{difference or 0}`",
            ),
        )
    for u in sorted(values, key=lambda s: s.name):
        if u not in printed.free_symbols:
            CHECKS.run(f"{subject}: solved {u.name[len(UNKNOWN):]}", lambda: "not in the printed formula")
            continue

        def borne_out(u=u):
            problem = solved_value_problem(value, printed, values, u)
            if isinstance(problem, tuple):
                CHECKS.note(f"{subject}: {problem[1]}")
                return None
            return problem

        CHECKS.run(f"{subject}: solved {u.name[len(UNKNOWN):]}", borne_out)
    alt = record.get("alternative")
    if alt:
        conv = convention_key(alt["convention"])
        alt_values = {sp.Symbol(UNKNOWN + k): parse(v) for k, v in alt.get("values", {}).items()}

        def holds():
            derived_alt = target_value(target, assume, conv, tables)
            return equal(derived_alt, printed.subs(alt_values), "derived and printed")

        CHECKS.run(f"{subject}: holds {under(conv)}", holds)
    elif difference is not None and record.get("holds_under") is None:
        if unknowns(printed):  # where it holds depends on how one solves
            CHECKS.note(f"{subject}: that no tested convention reproduces it is not re-checked (unknowns)")
            return

        def nowhere():
            holding = [
                under(conv)
                for conv in CONVENTIONS
                if conv != PAPER_CONVENTION
                and canon(target_value(target, assume, conv, tables) - printed) == 0
            ]
            return f"it holds {'; '.join(holding)}" if holding else None

        CHECKS.run(f"{subject}: no tested convention reproduces it", nowhere)


# ---------------------------------------------------------------- schedules
#
# A schedule (issue 11): stages repeated cyclically from C = I; a stage that
# starts from C_s holds C_s for dwell_before, turns C = R_axis(theta)*C_s with
# theta going linearly from 0 to the angle over duration (about the block's
# own axis), then holds R_axis(angle)*C_s for dwell_after. The error is that
# of (17) with dphi = 0: dA_P = C^T (K1 + K2) C A_P + C^T K0. Each segment is
# integrated exactly in its local time tau in [0, L]:
#     V_end = V_start + int_0^L dA_P dtau,
#     S_end = S_start + L*V_start + int_0^L (L - tau) dA_P dtau,
# by linearity: dA_P is a polynomial in cos(theta), sin(theta), and SymPy
# integrates each of its monomials over the segment.

tau = sp.Symbol("tau", nonnegative=True)
_c, _s = sp.symbols("c s")  # cos(theta), sin(theta) of a turn


def axis_rotation(axis, c, s):
    """R_x, R_y, R_z (right-handed), of cos c and sin s."""
    if axis == "x":
        return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    if axis == "z":
        return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    raise ValueError(f"unknown axis {axis!r}")


def exact_angle_rotation(axis, degrees):
    """R_axis(angle) exactly (cos and sin of the rational angle in degrees)."""
    a = degrees * sp.pi / 180
    return axis_rotation(axis, sp.cos(a), sp.sin(a))


def schedule_error(orientation):
    """dA_P (17), dphi = 0, for the orientation C."""
    return orientation.T * sensor_error(orientation * A_P)


def integrate_segment(vector, theta, length):
    """(int_0^L v dtau, int_0^L (L - tau) v dtau), v a polynomial in c, s
    standing for cos(theta(tau)), sin(theta(tau))."""
    cache = {}

    def monomial(i, j):
        if (i, j) not in cache:
            f = sp.cos(theta) ** i * sp.sin(theta) ** j
            cache[(i, j)] = (
                sp.integrate(f, (tau, 0, length)),
                sp.integrate((length - tau) * f, (tau, 0, length)),
            )
        return cache[(i, j)]

    once, twice = [], []
    for x in vector:
        poly = sp.Poly(sp.expand(x), _c, _s)
        v = s = sp.Integer(0)
        for (i, j), k in poly.terms():
            a, b = monomial(i, j)
            v += k * a
            s += k * b
        once.append(sp.expand(v))
        twice.append(sp.expand(s))
    return sp.Matrix(once), sp.Matrix(twice)


def schedule_cycle(stages):
    """dV(T_c), dS(T_c) after one cycle, and T_c, integrated segment by segment."""
    orientation = sp.eye(3)
    v, s = sp.zeros(3, 1), sp.zeros(3, 1)
    cycle = sp.Integer(0)

    def hold(length):
        nonlocal v, s, cycle
        if length == 0:
            return
        e = schedule_error(orientation).applyfunc(sp.expand)
        s = s + length * v + length**2 / 2 * e
        v = v + length * e
        cycle += length

    for stage in stages:
        axis = stage["axis"]
        angle = sp.Rational(stage["angle"])
        duration = sp.Rational(stage["duration"])
        hold(sp.Rational(stage["dwell_before"]))
        if duration > 0:
            turning = axis_rotation(axis, _c, _s) * orientation
            theta = angle * sp.pi / 180 * tau / duration
            once, twice = integrate_segment(schedule_error(turning), theta, duration)
            s = s + duration * v + twice
            v = v + once
            cycle += duration
        elif angle != 0:
            raise ValueError(f"a stage of no duration turns {angle} degrees")
        orientation = (exact_angle_rotation(axis, angle) * orientation).applyfunc(sp.expand)
        hold(sp.Rational(stage["dwell_after"]))
    return v.applyfunc(sp.expand), s.applyfunc(sp.expand), cycle


def structurally_equal(a, b):
    d = sp.expand(a - b)
    return d == 0 or sp.simplify(d) == 0


def check_schedule(record):
    name = record["scheme"]
    subject = f"schedule {name}: one cycle"
    state = {}

    def build():
        state["v"], state["s"], state["cycle"] = schedule_cycle(record["stages"])
        return equal(state["cycle"], parse(record["cycle"]), "T_c in SymPy and rotmod's")

    CHECKS.run(f"{subject}, T_c", build)
    if "v" not in state:
        return
    for q, mine in (("dV", state["v"]), ("dS", state["s"])):
        m, b = split(list(mine))
        stated = record[q]
        for i, j in for_matrix:
            CHECKS.run(
                f"{subject}, {q}(T_c).M[{AXES[i]}{AXES[j]}]",
                lambda x=m[i][j], text=stated["multiplicative"][i][j]: None
                if structurally_equal(x, parse(text))
                else f"SymPy gives {show(x)}, rotmod {text}",
            )
        for i in range(3):
            CHECKS.run(
                f"{subject}, {q}(T_c).b[{AXES[i]}]",
                lambda x=b[i], text=stated["bias"][i]: None
                if structurally_equal(x, parse(text))
                else f"SymPy gives {show(x)}, rotmod {text}",
            )


# ---------------------------------------------------------------- gyros
#
# The gyro channel (issue 18), rebuilt here from its definitions: the
# block's rate relative to P, w_rel, from dC/dt = -[w_rel x] C (derived from
# C, not assumed); the gyro error dw_O = (G1 + G2) w_rel + G0 (G2 with a zero
# diagonal, row = output axis); mount "block": dpsi/dt = C^T dw_O; mount
# "platform": dpsi/dt = G0; then dV/dt = psi x A_P, dS/dt = dV, all from 0
# (the accelerometers' part is checked above: the errors are linear).
# psi, dV, dS are integrated exactly, and each per-parameter form rotmod
# exports (DATA["gyro"]) is compared with the coefficient of its parameter:
# continuous rotation C = R_y(w*t) (12) at any T and at T = 2*pi*n/w, the
# static platform C = I, and one cycle of each exported schedule.

G0 = [declared("G0" + a) for a in AXES]
G1 = [declared("G1" + a) for a in AXES]
GAMMA = {
    (i, j): declared(f"gamma_{AXES[i]}{AXES[j]}")
    for i in range(3)
    for j in range(3)
    if i != j
}
G_RATE = sp.diag(*G1) + sp.Matrix(3, 3, lambda i, j: GAMMA.get((i, j), 0))
G_BIAS = sp.Matrix(G0)
# The parameters checked are those of this script's own gyro model, read off
# its matrices: a family added to G_RATE or G_BIAS is checked without another
# edit, and one rotmod exports that the model lacks fails (check_gyro_forms).
GYRO_PARAMETERS = sorted(G_RATE.free_symbols | G_BIAS.free_symbols, key=lambda x: x.name)
_u = sp.Symbol("u", nonnegative=True)


def relative_rate(c, var):
    """w_rel = -vee(dC/dt C^T), after checking that dC/dt C^T is skew."""
    m = (sp.diff(c, var) * c.T).applyfunc(lambda x: sp.simplify(sp.expand(x)))
    if (m + m.T).applyfunc(sp.simplify) != sp.zeros(3, 3):
        raise ValueError(f"dC/dt C^T is not skew for C = {c}")
    return -sp.Matrix([m[2, 1], m[0, 2], m[1, 0]])


def gyro_drive(mount, c, var):
    """dpsi/dt for the orientation c(var)."""
    if mount == "platform":
        return G_BIAS
    if mount != "block":
        raise ValueError(f"unknown mount {mount!r}")
    return (c.T * (G_RATE * relative_rate(c, var) + G_BIAS)).applyfunc(sp.expand)


def from_zero(vector, var, upper):
    """int_0^upper of each entry of vector(var)."""
    return vector.applyfunc(lambda x: sp.expand(sp.integrate(sp.expand(x), (var, 0, upper))))


def gyro_at_end(mount, c):
    """psi(T), dV(T), dS(T) for the orientation c(t) from zero."""
    psi = from_zero(gyro_drive(mount, c, t), t, T)
    dv = from_zero(psi.subs(T, t).cross(A_P), t, T)
    ds = from_zero(dv.subs(T, t), t, T)
    return psi, dv, ds


def gyro_schedule_cycle(stages, mount):
    """psi, dV, dS after one cycle of the stages, segment by segment in the
    local time tau: psi(tau) = psi_s + int_0^tau drive, dV_e = dV_s +
    int_0^L psi x A_P, dS_e = dS_s + L dV_s + int_0^L (L - tau) psi x A_P."""
    state = {"C": sp.eye(3), "psi": sp.zeros(3, 1), "v": sp.zeros(3, 1), "s": sp.zeros(3, 1)}

    def segment(c, length):
        if length == 0:
            return
        drive = gyro_drive(mount, c, tau)
        psi = state["psi"] + from_zero(drive.subs(tau, _u), _u, tau)
        force = psi.cross(A_P).applyfunc(sp.expand)
        state["s"] = (
            state["s"] + length * state["v"] + from_zero((length - tau) * force, tau, length)
        )
        state["v"] = state["v"] + from_zero(force, tau, length)
        state["psi"] = psi.subs(tau, length).applyfunc(sp.expand)

    for stage in stages:
        axis = stage["axis"]
        angle = sp.Rational(stage["angle"])
        duration = sp.Rational(stage["duration"])
        segment(state["C"], sp.Rational(stage["dwell_before"]))
        if duration > 0:
            theta = angle * sp.pi / 180 * tau / duration
            segment(axis_rotation(axis, sp.cos(theta), sp.sin(theta)) * state["C"], duration)
        state["C"] = (exact_angle_rotation(axis, angle) * state["C"]).applyfunc(sp.expand)
        segment(state["C"], sp.Rational(stage["dwell_after"]))
    return state["psi"], state["v"], state["s"]


def check_gyro_forms(subject, mine, record, compare):
    """One check per parameter and quantity: the coefficient of the
    parameter in SymPy's psi, dV, dS against rotmod's three entries."""
    listed = {p["symbol"]: p for p in record["parameters"]}
    known = {p.name for p in GYRO_PARAMETERS}
    for name in sorted(set(listed) - known):
        CHECKS.run(
            f"{subject} {name}",
            lambda name=name: f"rotmod exports forms of {name}, which this script's gyro model (G_RATE, G_BIAS) does not have",
        )
    for parameter in GYRO_PARAMETERS:
        for q, vector in zip(("psi", "dV", "dS"), mine):

            def check(parameter=parameter, q=q, vector=vector):
                stated = listed.get(parameter.name)
                if stated is None:
                    return f"rotmod exports no forms of {parameter.name}"
                for i in range(3):
                    x = sp.diff(vector[i], parameter)
                    if not compare(x, parse(stated[q][i])):
                        return f"[{AXES[i]}]: SymPy gives {show(x)}, rotmod {stated[q][i]}"
                return None

            CHECKS.run(f"{subject} d{q}/d{parameter.name}", check)


def equal_at(periods):
    def compare(a, b):
        if periods == "whole":
            a, b = at_whole_periods(a), at_whole_periods(b)
        return equal(a, b) is None

    return compare


def check_gyro():
    data = DATA["gyro"]
    c = axis_rotation("y", sp.cos(w * t), sp.sin(w * t))  # (12)
    cache = {}
    for record in data["continuous"]:
        mount, periods = record["mount"], record["periods"]
        if mount not in cache:
            cache[mount] = gyro_at_end(mount, c)
        label = "any T" if periods == "any" else "whole periods"
        subject = f"gyro (continuous, mount {mount}, {label})"
        check_gyro_forms(subject, cache[mount], record, equal_at(periods))
    for record in data["static"]:
        mount = record["mount"]
        subject = f"gyro (static, mount {mount})"
        check_gyro_forms(subject, gyro_at_end(mount, sp.eye(3)), record, equal_at("any"))
    stages = {r["scheme"]: r["stages"] for r in DATA["schedules"]}
    for scheme in data["schedules"]:
        for record in scheme["mounts"]:
            mount = record["mount"]
            subject = f"gyro schedule {scheme['scheme']}: one cycle, mount {mount},"
            mine = gyro_schedule_cycle(stages[scheme["scheme"]], mount)
            check_gyro_forms(subject, mine, record, structurally_equal)


# ---------------------------------------------------------------- the Schuler loop


def is_zero(e):
    """True when e (cos, sin of w*T and w_s*T, rational in w, w_s) is 0:
    over a common denominator, its numerator with the atoms as exponentials
    expands to 0; simplify() only where that is not conclusive."""
    numerator = sp.numer(sp.together(sp.expand(e)))
    if sp.expand(sp.expand(numerator.rewrite(sp.exp)), power_exp=True) == 0:
        return True
    return sp.simplify(e) == 0


def check_navigation():
    """Each form of `derive --navigation`, by substitution into the
    oscillator its channel obeys: the loop closed, no Earth rate, the
    vertical held, so on x and z dS'' + w_s^2 dS = f with f this script's
    own dV' of the open loop (dA_P = C^T dA_B(C A_P) + psi x A_P, the gyros
    on the block), dS' = dV and dS(0) = dV(0) = 0; y is 0; psi is the gyro
    channel's."""
    resonance = {q: 1 / (m**2 * w**2 - W_S**2) for m, q in RESONANCE.items()}
    platforms = {
        "continuous": axis_rotation("y", sp.cos(w * t), sp.sin(w * t)),  # (12)
        "static": sp.eye(3),
    }
    accelerometers = D1 + [ALPHA[k] for k in sorted(ALPHA)] + D0
    for platform, c in platforms.items():
        psi = gyro_at_end("block", c)[0]
        force = ((c.T * sensor_error(c * A_P)) + psi.subs(T, t).cross(A_P)).applyfunc(sp.expand)
        listed = {p["symbol"]: p for p in DATA["navigation"][platform]}
        for parameter in accelerometers + GYRO_PARAMETERS:

            def check(parameter=parameter, psi=psi, force=force, listed=listed):
                stated = listed.get(parameter.name)
                if stated is None:
                    return f"rotmod exports no forms of {parameter.name}"
                for i in range(3):
                    p, v, s = (parse(stated[q][i]).subs(resonance) for q in ("psi", "dV", "dS"))
                    if not is_zero(p - sp.diff(psi[i], parameter)):
                        return f"psi[{AXES[i]}]: SymPy gives {show(sp.diff(psi[i], parameter))}, rotmod {stated['psi'][i]}"
                    f = sp.diff(force[i], parameter).subs(t, T) if i != 1 else sp.Integer(0)
                    if i == 1 and (s != 0 or v != 0):
                        return "[y]: the held vertical's dV, dS are not 0"
                    for what, r in (
                        ("dS'' + w_s^2 dS - f", sp.diff(s, T, 2) + W_S**2 * s - f),
                        ("dS' - dV", sp.diff(s, T) - v),
                        ("dS(0)", s.subs(T, 0)),
                        ("dV(0)", v.subs(T, 0)),
                    ):
                        if i != 1 and not is_zero(r):
                            return f"[{AXES[i]}]: {what} = {show(sp.simplify(r))}, not 0"
                return None

            CHECKS.run(f"navigation ({platform}) {parameter.name}", check)


# ---------------------------------------------------------------- run


def main():
    check_model()
    tables = load_derivations()
    for key, table in tables.items():
        periods = key[2]
        if periods == "any":
            check_any_t(key, table)
        else:
            check_whole(key, table, tables)
        if key[1] == "first-order":
            check_first_order(key, table, tables)
    for record in DATA["claims"]:
        subject = f"claim ({record.get('equation')}) {record.get('entry')}"
        CHECKS.guard(subject, lambda record=record: check_claim(record, tables))
    for record in DATA.get("schedules", []):
        CHECKS.guard(f"schedule {record.get('scheme')}", lambda record=record: check_schedule(record))
    CHECKS.guard("gyro", check_gyro)
    CHECKS.guard("navigation", check_navigation)
    for text in CHECKS.notes:
        print(f"note: {text}")
    print(
        f"note: {len(tables)} derivations, {len(DATA['claims'])} claims and "
        f"{len(DATA.get('schedules', []))} schedules "
        f"checked in {time.time() - STARTED:.1f} s with SymPy {sp.__version__}"
    )
    print(f"{CHECKS.passed} passed, {CHECKS.failed} failed")
    return 1 if CHECKS.failed else 0


if __name__ == "__main__":
    sys.exit(main())
