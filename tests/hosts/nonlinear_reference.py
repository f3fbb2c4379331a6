"""An independent integration of FullCar with nonlinear seat and suspension elements, in Python,
for the host tests (Model Exchange here; Co-Simulation may reuse it).

The car is paper eq. 6 written from Table 1's parameters (read by name from the FMU's
modelDescription start values, overridden by the test's start values): q = (seat z, body z,
pitch theta (nose down), roll phi (left up), wheel z FR, FL, RR, RL), a body point (x, y) moving
by z - x theta + y phi, the seat at (seat.x, seat.y), the suspensions at (lf, -br), (lf, bl),
(-lr, -br), (-lr, bl), linear tires k_t (q_w - zr_w) + c_t (q_w' - zr_w'). It is NOT split
into linear matrices and a remainder as the FMU is: each element's whole tension F(s, s') acts
on the elongation s = d.q (extension positive) of its row d, as the element law is defined
(src/model/elements.rs, docs/domain.md 6):

- spring: k s, or the tabulated curve F_s(s) (piecewise linear through its points, continued
  linearly past its ends with the end segments' slopes);
- damper: c s' in bump (s' < 0), r c s' in rebound (s' >= 0), r = rebound_ratio; or the
  tabulated curve F_d(s');
- bump stop (s < -g): adds -max(0, k_b p - c_b s'), p = -s - g; rebound stop (s > g): adds
  max(0, k_r p + c_r s'), p = s - g.

M q'' = -sum_e d_e F_e(s_e, s_e') - sum_w u_w (k_t (q_w - zr_w) + c_t (q_w' - zr_w')).

The road is piecewise constant in time (kerbs: steps of the wheels' road heights at given
times): between steps zr' = 0; at a step of dzr the tire damping's impulse c_t dzr delta(t)
changes the wheel's velocity by c_t dzr / m_w, which the integration applies there.
scipy's solve_ivp (DOP853) integrates each piece; the element laws' switching functions are
its events.
"""

import numpy as np
from scipy.integrate import solve_ivp

WHEELS = ["fr", "fl", "rr", "rl"]
# Elements in order: the seat, then the suspensions FR, FL, RR, RL (their parameter prefix).
SITES = ["seat", "front", "front", "rear", "rear"]


def defaults(md):
    """Every Real/Integer parameter's start value from a modelDescription, by name."""
    out = {}
    for v in md.modelVariables:
        if v.causality == "parameter" and v.start is not None and v.type in ("Real", "Integer", "Float64", "Int32"):
            out[v.name] = float(v.start)
    return out


class Curve:
    """A piecewise-linear curve through (x, y), continued linearly past both ends."""

    def __init__(self, x, y):
        self.x, self.y = np.asarray(x, float), np.asarray(y, float)

    def __call__(self, s):
        x, y = self.x, self.y
        i = int(np.clip(np.searchsorted(x, s, side="left") - 1, 0, len(x) - 2))
        return y[i] + (y[i + 1] - y[i]) / (x[i + 1] - x[i]) * (s - x[i])


class Element:
    """One element's force law from its site's parameters."""

    def __init__(self, p, site, k, c):
        g = lambda n: p[f"{site}.{n}"]
        self.k, self.c, self.r = k, c, g("rebound_ratio")
        nd, ns = int(g("damper_points")), int(g("spring_points"))
        self.damper = Curve([g(f"damper_v{i}") for i in range(1, nd + 1)],
                            [g(f"damper_f{i}") for i in range(1, nd + 1)]) if nd else None
        self.spring = Curve([g(f"spring_x{i}") for i in range(1, ns + 1)],
                            [g(f"spring_f{i}") for i in range(1, ns + 1)]) if ns else None
        self.bump = (g("bump_stop_gap"), g("bump_stop_k"), g("bump_stop_c"))
        self.rebound = (g("rebound_stop_gap"), g("rebound_stop_k"), g("rebound_stop_c"))

    def tension(self, s, v):
        f = self.spring(s) if self.spring else self.k * s
        if self.damper:
            f += self.damper(v)
        else:
            f += (self.r * self.c if v >= 0 else self.c) * v
        gap, k, c = self.bump
        if k > 0 and -s > gap:
            f -= max(0.0, k * (-s - gap) - c * v)
        gap, k, c = self.rebound
        if k > 0 and s > gap:
            f += max(0.0, k * (s - gap) + c * v)
        return f

    def bump_switch(self, s, v):
        """Positive exactly while the bump stop pushes (its contact set's boundary is the event)."""
        gap, k, c = self.bump
        return -s - gap - max(0.0, c * v / k) if k > 0 else 1.0


class Car:
    """FullCar's 8 degrees of freedom with the elements of parameter set `p` (names as the FMU's)."""

    def __init__(self, p):
        self.p = p
        lf, lr, bl, br = p["geometry.lf"], p["geometry.lr"], p["geometry.bl"], p["geometry.br"]
        self.m = np.array([p["seat.m"], p["body.m"], p["body.I_pitch"], p["body.I_roll"]]
                          + [p["wheel.m"]] * 4)

        def body_point(x, y):
            d = np.zeros(8)
            d[1], d[2], d[3] = 1.0, -x, y
            return d

        seat = -body_point(p["seat.x"], p["seat.y"])
        seat[0] += 1.0
        rows, laws = [seat], [Element(p, "seat", p["seat.k"], p["seat.c"])]
        for w, (x, y) in enumerate([(lf, -br), (lf, bl), (-lr, -br), (-lr, bl)]):
            d = body_point(x, y)
            d[4 + w] -= 1.0
            axle = "front" if w < 2 else "rear"
            rows.append(d)
            laws.append(Element(p, axle, p[f"{axle}.k_susp"], p[f"{axle}.c_susp"]))
        self.rows, self.laws = np.array(rows), laws
        self.kt = np.array([p["front.k_tire"]] * 2 + [p["rear.k_tire"]] * 2)
        self.ct = np.array([p["front.c_tire"]] * 2 + [p["rear.c_tire"]] * 2)

    def acceleration(self, q, qd, zr):
        """q'' on road heights zr (zr' = 0 between the road's steps)."""
        s, v = self.rows @ q, self.rows @ qd
        f = np.array([law.tension(s[e], v[e]) for e, law in enumerate(self.laws)])
        gen = -self.rows.T @ f
        gen[4:] -= self.kt * (q[4:] - zr) + self.ct * qd[4:]
        return gen / self.m

    def linear_matrices(self):
        """M, K of eq. 6 with the Table 1 springs (for the modal check of the linear car)."""
        k = sum(law.k * np.outer(d, d) for d, law in zip(self.rows, self.laws))
        k[4:, 4:] += np.diag(self.kt)
        return np.diag(self.m), k

    def elongations(self, y):
        return self.rows @ y[:8], self.rows @ y[8:]

    def bump_switches(self, y):
        """The bump stops' switching functions of the suspensions FR, FL, RR, RL."""
        s, v = self.elongations(y)
        return [self.laws[e].bump_switch(s[e], v[e]) for e in range(1, 5)]

    def run(self, steps, t_end, t_eval, rtol=1e-10, atol=1e-13, events=()):
        """Integrates from rest at zero road until t_end; the road steps at `steps`
        [(t, dz[4])...]. Returns (t, q, qd, qdd) at the times of t_eval strictly between steps,
        and each event function's crossing times (functions of (t, y))."""
        y = np.zeros(16)
        zr = np.zeros(4)
        bounds = [0.0] + [t for t, _ in steps] + [t_end]
        jumps = [dz for _, dz in steps] + [None]
        out_t, out_y, crossings = [], [], [[] for _ in events]
        rhs = lambda t, y: np.concatenate([y[8:], self.acceleration(y[:8], y[8:], zr)])
        for a, b, dz in zip(bounds[:-1], bounds[1:], jumps):
            inside = [t for t in t_eval if a + 1e-12 < t < b - 1e-12]
            sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=rtol, atol=atol,
                            t_eval=inside + [b], events=list(events) or None)
            assert sol.success, sol.message
            out_t.extend(sol.t[:-1])
            out_y.extend(sol.y.T[:-1])
            if events:
                for i, te in enumerate(sol.t_events):
                    crossings[i].extend(te)
            y = sol.y[:, -1]
            if dz is not None:
                dz = np.asarray(dz, float)
                y = y.copy()
                y[12:] += self.ct * dz / self.m[4:]
                zr = zr + dz
        ys = np.array(out_y)
        t = np.array(out_t)
        road = self.road_at(t, steps)
        qdd = np.array([self.acceleration(v[:8], v[8:], z) for v, z in zip(ys, road)])
        return t, ys[:, :8], ys[:, 8:], qdd, crossings

    @staticmethod
    def road_at(t, steps):
        z = np.zeros((len(t), 4))
        for ts, dz in steps:
            z[np.asarray(t) > ts] += np.asarray(dz, float)
        return z


def road_input(steps, t_end):
    """fmpy's input signal of the road steps: each wheel's road.z_* piecewise constant (a
    repeated time row is a step, which fmpy treats as an input event)."""
    rows = [(0.0, np.zeros(4))]
    z = np.zeros(4)
    for t, dz in steps:
        rows.append((t, z.copy()))
        z = z + np.asarray(dz, float)
        rows.append((t, z.copy()))
    rows.append((t_end, z.copy()))
    dtype = [("time", np.float64)] + [(f"road.z_{w}", np.float64) for w in WHEELS]
    return np.array([(t, *z) for t, z in rows], dtype=dtype)
