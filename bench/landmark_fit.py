"""Least-squares fits of a 2D map to paired landmarks (src -> tgt), as 3x3 row-major matrices: the floor
a rigid / similarity / affine method can reach on a landmark pair (bench/realdata.py). Closed forms
(Umeyama / Procrustes for rigid and similarity, the normal equations for affine); standard library only,
since the benchmark scripts use nothing scripts/setup.sh does not install."""
import math


def _centred(pts):
    cx = sum(p[0] for p in pts) / len(pts)
    cy = sum(p[1] for p in pts) / len(pts)
    return (cx, cy), [(p[0] - cx, p[1] - cy) for p in pts]


def _rotation_scale(src, tgt, with_scale):
    (sx, sy), ps = _centred(src)
    (tx, ty), qs = _centred(tgt)
    dot = sum(p[0] * q[0] + p[1] * q[1] for p, q in zip(ps, qs))
    cross = sum(p[0] * q[1] - p[1] * q[0] for p, q in zip(ps, qs))
    theta = math.atan2(cross, dot)
    s = math.hypot(dot, cross) / sum(p[0] ** 2 + p[1] ** 2 for p in ps) if with_scale else 1.0
    c, si = s * math.cos(theta), s * math.sin(theta)
    return [[c, -si, tx - (c * sx - si * sy)], [si, c, ty - (si * sx + c * sy)], [0.0, 0.0, 1.0]]


def rigid(src, tgt):
    return _rotation_scale(src, tgt, False)


def similarity(src, tgt):
    return _rotation_scale(src, tgt, True)


def _solve3(a, b):
    """Gaussian elimination with partial pivoting for a 3x3 system."""
    m = [row[:] + [v] for row, v in zip(a, b)]
    for k in range(3):
        piv = max(range(k, 3), key=lambda r: abs(m[r][k]))
        m[k], m[piv] = m[piv], m[k]
        if abs(m[k][k]) < 1e-12:
            raise ValueError("affine fit: the landmarks are collinear")
        for r in range(k + 1, 3):
            f = m[r][k] / m[k][k]
            m[r] = [x - f * y for x, y in zip(m[r], m[k])]
    x = [0.0] * 3
    for k in (2, 1, 0):
        x[k] = (m[k][3] - sum(m[k][j] * x[j] for j in range(k + 1, 3))) / m[k][k]
    return x


def affine(src, tgt):
    ata = [[0.0] * 3 for _ in range(3)]
    atx, aty = [0.0] * 3, [0.0] * 3
    for p, q in zip(src, tgt):
        row = (p[0], p[1], 1.0)
        for i in range(3):
            for j in range(3):
                ata[i][j] += row[i] * row[j]
            atx[i] += row[i] * q[0]
            aty[i] += row[i] * q[1]
    return [_solve3(ata, atx), _solve3(ata, aty), [0.0, 0.0, 1.0]]


FITS = {"rigid": rigid, "similarity": similarity, "affine": affine}


def self_check():
    """The fits recover a known map exactly (raises AssertionError otherwise)."""
    src = [(10.0, 20.0), (300.0, 40.0), (120.0, 260.0), (280.0, 310.0), (50.0, 150.0)]
    a, t = math.radians(7.0), (12.5, -4.0)
    for name, s, shear in (("rigid", 1.0, 0.0), ("similarity", 1.08, 0.0), ("affine", 0.93, 0.05)):
        m = [[s * math.cos(a) + shear, -s * math.sin(a), t[0]], [s * math.sin(a), s * math.cos(a), t[1]]]
        tgt = [(m[0][0] * x + m[0][1] * y + m[0][2], m[1][0] * x + m[1][1] * y + m[1][2]) for x, y in src]
        f = FITS[name](src, tgt)
        err = max(abs(f[i][j] - m[i][j]) for i in range(2) for j in range(3))
        assert err < 1e-9, "%s fit off by %g" % (name, err)
