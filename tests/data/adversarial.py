"""Adversarial missions for `quadplan validate --jsonl`: every field at a typical value, at an end of
its accepted range or log-uniform across it; hover close to the thrust limit or far from it; moves
from 1e-6 to 1e6 m; moving ends; rotor faults; both models, degree pairs and objectives.

python3 tests/data/adversarial.py N SEED | quadplan validate --jsonl   (README "Where the walk's budget runs out")

Some missions are refused as input (an end with z'' <= -g under model (5)): `refused` counts them.
"""
import json, math, random, sys
r = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 1)
def logu(a, b): return math.exp(r.uniform(math.log(a), math.log(b)))
def pick(typ, lo, hi, p_ext=0.3):
    u = r.random()
    if u < p_ext / 3: return lo
    if u < 2 * p_ext / 3: return hi
    if u < p_ext: return logu(lo, hi)
    return typ
n = int(sys.argv[1])
for i in range(n):
    deg = r.choice(["5/9", "3/7"])
    model = r.choice(["hover", "small-angle"])
    obj = r.choice(["time", "time", "energy", {"weighted": r.choice([0.0, 1.0, r.random(), 1e-9, 1 - 1e-9])}])
    if model == "small-angle": obj = "time"
    mass = pick(2.0, 1e-3, 1e4); g = pick(9.8, 1e-2, 1e3)
    # thrust_max so that hover needs a fraction h of it: near 1 (tight) or small
    h = r.choice([r.uniform(0.05, 0.9), 1 - logu(1e-12, 1e-2), logu(1e-6, 0.05)])
    tmax = mass * g / (4 * h)
    if not (1e-3 <= tmax <= 1e7): tmax = min(max(tmax, 1e-3), 1e7)
    veh = {"mass": mass, "arm": pick(0.2, 1e-3, 1e2), "inertia": [pick(1.25, 1e-6, 1e6), pick(1.25, 1e-6, 1e6), pick(2.5, 1e-6, 1e6)],
           "yaw_moment": pick(1.0, 1e-4, 1e4), "thrust_max": tmax, "gravity": g}
    nxy = 5 if deg == "5/9" else 4; nz = 3 if deg == "5/9" else 2
    def state(moving):
        s = {}
        scale = r.choice([1e-6, 1e-3, 1.0, 10.0, 1e3, 1e6])
        for k, ln in [("x", nxy), ("y", nxy), ("z", nz), ("yaw", nz)]:
            v = [max(-1e6, min(1e6, r.uniform(-1, 1) * scale))]
            if moving:
                v += [max(-1e6, min(1e6, r.uniform(-1, 1) * scale * r.choice([1e-3, 1e-1, 1.0]))) for _ in range(r.randint(0, ln - 1))]
            if k == "yaw": v = [max(-6.0, min(6.0, x)) for x in v]
            s[k] = v
        return s
    m = {"degrees": deg, "model": model, "objective": obj, "horizon": pick(1000.0, 1e-3, 1e6),
         "vehicle": veh, "start": state(r.random() < 0.4), "goal": state(r.random() < 0.3),
         "limits": {"margin": r.choice([0.0, 0.1, r.uniform(0, 0.49), 0.4999999]),
                    "loss": [r.choice([0.0, 0.0, 0.0, r.uniform(0, 0.9), 0.999999]) for _ in range(4)]}}
    if model == "hover" and r.random() < 0.3:
        m["limits"]["pitch_max"] = pick(0.3, 1e-6, math.pi / 2)
        m["limits"]["roll_max"] = pick(0.3, 1e-6, math.pi / 2)
    if r.random() < 0.1:
        m["limits"]["ignore_upper"] = [r.randint(1, 4)]
    print(json.dumps(m))
