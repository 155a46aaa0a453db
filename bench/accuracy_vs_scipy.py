"""Accuracy side by side with scipy on the mpmath vectors of testdata/ (errors in rad or ulp).

Run from the repository root with the venv: .venv/bin/python bench/accuracy_vs_scipy.py
"""
import json, numpy as np
from scipy.spatial.transform import Rotation as S
import quatkit as qk
d = json.load(open(__import__('pathlib').Path(__file__).resolve().parent.parent / 'testdata' / 'vectors.json'))
def rot_err(q, hi, lo):
    q = np.asarray(q, float); hi = np.asarray(hi); lo = np.asarray(lo)
    if q @ hi < 0: q = -q
    dd = (q - hi) - lo
    dd = dd - (dd @ hi) * hi
    return 2 * np.linalg.norm(dd)
eps = np.finfo(float).eps
# MRP: q -> p
wq = ws = 0
for c in d['mrp']:
    q = np.array(c['q']); hi = np.array(c['p']); lo = np.array(c['p_lo'])
    pq = qk.Rotation.from_quat(q).as_mrp()
    ps = S.from_quat([q[1], q[2], q[3], q[0]]).as_mrp()
    e = lambda p: min(np.linalg.norm((p - hi) - lo), np.linalg.norm((-p - hi) - lo)) / eps
    wq, ws = max(wq, e(pq)), max(ws, e(ps))
print(f"q->MRP ulp: quatkit {wq:.2f} scipy {ws:.2f}")
wq = ws = 0
for c in d['mrp_to_quat']:
    p = np.array(c['p']); hi = c['q']; lo = c['q_lo']
    wq = max(wq, rot_err(qk.Rotation.from_mrp(p).as_quat(), hi, lo))
    x, y, z, w = S.from_mrp(p).as_quat(); ws = max(ws, rot_err([w, x, y, z], hi, lo))
print(f"MRP->q rad: quatkit {wq:.2e} scipy {ws:.2e}")
wq = ws = 0
for c in d['mean']:
    qs = np.array(c['quats']); w = None if c['weights'] is None else np.array(c['weights'])
    m = qk.Rotation.from_quat(qs).mean(weights=w).as_quat()
    x, y, z, ww = S.from_quat(qs[:, [1, 2, 3, 0]]).mean(weights=w).as_quat()
    wq = max(wq, rot_err(m, c['q'], c['q_lo'])); ws = max(ws, rot_err([ww, x, y, z], c['q'], c['q_lo']))
print(f"mean rad: quatkit {wq:.2e} scipy {ws:.2e}")
wq = ws = 0
for c in d['matrix_to_quat']:
    m = np.array(c['m']).reshape(3, 3)
    wq = max(wq, rot_err(qk.Rotation.from_matrix(m).as_quat(), c['q'], c['q_lo']))
    x, y, z, w = S.from_matrix(m).as_quat(); ws = max(ws, rot_err([w, x, y, z], c['q'], c['q_lo']))
print(f"matrix->q rad: quatkit {wq:.2e} scipy {ws:.2e}")
wq = ws = 0
for c in d['rotvec_log']:
    q = np.array(c['q']); hi = np.array(c['v']); lo = np.array(c['v_lo'])
    n = np.linalg.norm(hi)
    if n == 0 or n < 1e-200: continue
    vq = qk.Rotation.from_quat(q).as_rotvec(); vs = S.from_quat([q[1], q[2], q[3], q[0]]).as_rotvec()
    wq = max(wq, np.linalg.norm((vq - hi) - lo) / n / eps); ws = max(ws, np.linalg.norm((vs - hi) - lo) / n / eps)
print(f"rotvec log rel ulp (|v|>1e-200): quatkit {wq:.2f} scipy {ws:.2f}")
wq = ws = 0
for c in d['slerp']:
    q0, q1, h = np.array(c['q0']), np.array(c['q1']), c['h']
    a = qk.slerp(qk.Rotation.from_quat(q0), qk.Rotation.from_quat(q1), h).as_quat()
    from scipy.spatial.transform import Slerp as SS
    r = S.from_quat([q0[[1,2,3,0]], q1[[1,2,3,0]]]); x, y, z, w = SS([0, 1], r)(h).as_quat()
    wq = max(wq, rot_err(a, c['q'], c['q_lo'])); ws = max(ws, rot_err([w, x, y, z], c['q'], c['q_lo']))
print(f"slerp rad: quatkit {wq:.2e} scipy {ws:.2e}")
