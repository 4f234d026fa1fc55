#!/usr/bin/env python3
"""The benchmark's chains in CasADi, transcribed three ways, to find why their iterations grow.

The chain of spacetime-benchmark (uniform 0.5 m, 1 kg rods on driven pin joints, from hanging to
horizontal at rest in 1 s, least integral of squared torques) on Hermite-Simpson with 50
intervals, Simpson's weights on the 101 points, from the same linear guess as spacetime's
generated one (q linear in time, its speed constant), solved by CasADi's Ipopt (tol 1e-8):

  implicit  spacetime's own transcription: variables q, v, a at every point, the defects linear in
            them, and the torques tau = ID(q, v, a) (inverse dynamics) inside the objective;
  lifted    the same, plus tau as variables at every point with rows tau = ID(q, v, a): the
            objective becomes convex and the dynamics' nonlinearity moves into the rows;
  forward   the textbook one: variables q, v, tau, and a = M(q)^-1 (tau - h(q, v)) in the defects.

    python Tests/Benchmarks/chain_formulations.py implicit,lifted,forward 4,8

It needs CasADi (pip install casadi numpy, in a virtual environment): a cross-check run by hand,
not a ctest and not a dependency of the build. Tests/Benchmarks/RESULTS.md keeps dated figures.
"""
import sys, math
import casadi as ca
L, m, g = 0.5, 1.0, 9.81
I = m * L * L / 12

def dynamics(n):
    q = ca.SX.sym("q", n); v = ca.SX.sym("v", n)
    th = ca.cumsum(q); om = ca.cumsum(v)
    T = 0; V = 0; px = 0; py = 0; vx = 0; vy = 0
    for k in range(n):
        cx = px + L / 2 * ca.cos(th[k]); cy = py + L / 2 * ca.sin(th[k])
        cvx = vx - L / 2 * ca.sin(th[k]) * om[k]; cvy = vy + L / 2 * ca.cos(th[k]) * om[k]
        T += 0.5 * m * (cvx**2 + cvy**2) + 0.5 * I * om[k]**2
        V += m * g * cy
        px += L * ca.cos(th[k]); py += L * ca.sin(th[k])
        vx += -L * ca.sin(th[k]) * om[k]; vy += L * ca.cos(th[k]) * om[k]
    M = ca.hessian(T, v)[0]
    p = ca.gradient(T, v)
    # h = d/dt(dT/dv) - M a - dT/dq + dV/dq = (dp/dq) v - dT/dq + dV/dq
    h = ca.jtimes(p, q, v) - ca.gradient(T, q) + ca.gradient(V, q)
    a = ca.SX.sym("a", n)
    ID = ca.Function("ID", [q, v, a], [M @ a + h])
    tau = ca.SX.sym("tau", n)
    FD = ca.Function("FD", [q, v, tau], [ca.solve(M, tau - h)])
    return ID, FD

def solve(n, form, N=50, tf=1.0):
    ID, FD = dynamics(n)
    P = 2 * N + 1; hstep = tf / N
    w = [0.0] * P
    for k in range(N):
        w[2 * k] += hstep / 6; w[2 * k + 1] += 4 * hstep / 6; w[2 * k + 2] += hstep / 6
    opti = ca.Opti()
    Q = opti.variable(n, P); Vv = opti.variable(n, P)
    q0 = [-math.pi / 2] + [0] * (n - 1); q1 = [0] * n
    if form == "forward":
        U = opti.variable(n, P)
        A = ca.horzcat(*[FD(Q[:, p], Vv[:, p], U[:, p]) for p in range(P)])
        J = sum(w[p] * ca.sumsqr(U[:, p]) for p in range(P))
    else:
        A = opti.variable(n, P)
        if form == "lifted":
            U = opti.variable(n, P)
            for p in range(P): opti.subject_to(U[:, p] == ID(Q[:, p], Vv[:, p], A[:, p]))
            J = sum(w[p] * ca.sumsqr(U[:, p]) for p in range(P))
        else:
            J = sum(w[p] * ca.sumsqr(ID(Q[:, p], Vv[:, p], A[:, p])) for p in range(P))
    for k in range(N):
        i, mi, j = 2 * k, 2 * k + 1, 2 * k + 2
        for X, F in ((Q, Vv), (Vv, A)):
            opti.subject_to(X[:, mi] == (X[:, i] + X[:, j]) / 2 + hstep / 8 * (F[:, i] - F[:, j]))
            opti.subject_to(X[:, j] - X[:, i] == hstep / 6 * (F[:, i] + 4 * F[:, mi] + F[:, j]))
    opti.subject_to(Q[:, 0] == q0); opti.subject_to(Q[:, -1] == q1)
    opti.subject_to(Vv[:, 0] == 0); opti.subject_to(Vv[:, -1] == 0)
    opti.minimize(J)
    for p in range(P):
        s = p / (P - 1)
        opti.set_initial(Q[:, p], [q0[i] + s * (q1[i] - q0[i]) for i in range(n)])
        opti.set_initial(Vv[:, p], [(q1[i] - q0[i]) / tf for i in range(n)])
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "max_iter": 3000, "tol": 1e-8})
    try:
        sol = opti.solve(); st = opti.stats()
    except RuntimeError:
        st = opti.stats(); sol = opti.debug
    return st["return_status"], st["iter_count"], float(sol.value(J))

if __name__ == "__main__":
    forms = sys.argv[1].split(","); links = [int(x) for x in sys.argv[2].split(",")]
    for n in links:
        for f in forms:
            print(f"links {n:2d} {f:9s}", *solve(n, f), flush=True)
