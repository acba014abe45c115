#!/usr/bin/python3
"""Conformance vectors for spec/2.4-segmentation.md and the preprocessing entries of spec/4.3-preprocessing.md.

The expected outputs are computed here, independently of fovx: OpenCV's Python bindings for the
filters (cv2.filter2D correlates, cv2.Sobel, cv2.GaussianBlur, cv2.Canny with L2 gradients),
scipy.ndimage.label for connectivity (segmentation check, hysteresis), a brute-force upper hull in
numpy, and a numpy re-implementation of the spec's threshold rule and non-maximum suppression. The
preprocessing vectors are derived by hand (constant, black and one-pixel images).

Run from the repository root:  /usr/bin/python3 tools/vectors/edges_2_4.py > fixtures/vectors/2.4-edges.jsonl
Needs Debian's python3-numpy, python3-scipy and python3-opencv. Deterministic: fixed seed.
"""
import math

import cv2
import numpy as np
import scipy
from scipy import ndimage

from vectorfile import VectorFile

SEED = 20261214
rng = np.random.default_rng(SEED)
vectors = VectorFile()
emit = vectors.emit
EXACT = {"abs": 0, "why": "integer arithmetic on small integers, exact in double"}
FLOAT = {"abs": 1e-9, "why": "sums of a few dozen products of values up to 255 in double precision"}


def rows(a):
    return [[float(x) for x in row] for row in np.asarray(a, dtype=float)]


def random_image(h, w, hi=255):
    return rng.integers(0, hi + 1, size=(h, w)).astype(float)


def correlate(image, kernel, border=cv2.BORDER_REFLECT_101):
    return cv2.filter2D(image, cv2.CV_64F, np.asarray(kernel, dtype=float), borderType=border)


CENTRAL_X, CENTRAL_Y = [[-0.5, 0, 0.5]], [[-0.5], [0], [0.5]]
PREWITT_X, PREWITT_Y = [[-1, 0, 1]] * 3, [[-1, -1, -1], [0, 0, 0], [1, 1, 1]]
SOBEL_X, SOBEL_Y = [[-1, 0, 1], [-2, 0, 2], [-1, 0, 1]], [[-1, -2, -1], [0, 0, 0], [1, 2, 1]]

# EQ-2.39: the segmentation requirements, connectivity by scipy.ndimage.label.
def segmentation_case(labels, extra=None):
    h, w = labels.shape
    segments = []
    for value in sorted(set(labels.ravel()) - {-1}):
        v, u = np.nonzero(labels == value)
        segments.append({"u": [int(x) for x in u], "v": [int(x) for x in v]})
    if extra:
        segments.append(extra)
    owner = np.zeros((h, w), int)
    for s in segments:
        for u, v in zip(s["u"], s["v"]):
            owner[v, u] += 1
    connected = all(ndimage.label(_mask(s, h, w))[1] <= 1 for s in segments)
    complete, disjoint = bool((owner >= 1).all()), bool((owner <= 1).all())
    return {"width": w, "height": h, "segments": segments}, {"complete": complete, "disjoint": disjoint,
                                                              "connected": connected,
                                                              "holds": complete and disjoint and connected}


def _mask(segment, h, w):
    m = np.zeros((h, w), bool)
    m[segment["v"], segment["u"]] = True
    return m


two_regions = np.array([[0, 0, 1], [0, 1, 1], [0, 1, 1]])
split = np.array([[0, 1, 0], [1, 1, 1], [1, 1, 1]])
gap = np.array([[0, 0, -1], [0, 1, 1], [1, 1, 1]])
for labels, extra in [(two_regions, None), (split, None), (gap, None), (two_regions, {"u": [0], "v": [0]})]:
    inputs, outputs = segmentation_case(labels, extra)
    emit("EQ-2.39", inputs, outputs, {"abs": 0, "why": "booleans"})
# By hand: a segment listed from a pixel below the image owns the other four, one 4-connected region;
# the outside pixel breaks only "holds".
emit("EQ-2.39", {"width": 2, "height": 2, "segments": [{"u": [0, 0, 1, 0, 1], "v": [5, 0, 0, 1, 1]}]},
     {"complete": True, "disjoint": True, "connected": True, "holds": False}, {"abs": 0, "why": "booleans"},
     note="the first pixel lies outside the image (the eval fuzzer's finding)")
emit("EQ-2.39", {"width": 0, "height": 3, "segments": []}, error="width")
emit("EQ-2.39", {"width": 3, "height": -2, "segments": []}, error="height")
emit("EQ-2.39", {"width": 100000, "height": 100000, "segments": []}, error="image_size", limit=True,
     note="10^10 pixels: beyond the 10^8 the check allocates for")

# EQ-2.40, EQ-2.41, EQ-2.49: derivatives by correlation with OpenCV (BORDER_REFLECT_101).
for _ in range(3):
    image = random_image(5, 6)
    emit("EQ-2.40", {"image": rows(image)},
         {"du": rows(correlate(image, CENTRAL_X)), "dv": rows(correlate(image, CENTRAL_Y))}, EXACT)
ramp = np.fromfunction(lambda v, u: 3 * u + 5 * v, (5, 5))
for u, v, image in [(2, 2, ramp), (1, 3, ramp), (3, 1, random_image(4, 5))]:
    du, dv = correlate(image, CENTRAL_X)[v, u], correlate(image, CENTRAL_Y)[v, u]
    emit("EQ-2.41", {"image": rows(image), "u": u, "v": v}, {"gradient": [float(du), float(dv)]}, EXACT)
emit("EQ-2.41", {"image": rows(ramp), "u": 5, "v": 0}, error="u")
for op, (kx, ky) in [("central_difference", (CENTRAL_X, CENTRAL_Y)), ("prewitt", (PREWITT_X, PREWITT_Y)),
                     ("sobel", (SOBEL_X, SOBEL_Y))]:
    image = random_image(6, 7)
    outputs = {"D_x": rows(correlate(image, kx)), "D_y": rows(correlate(image, ky))}
    if op == "sobel":  # OpenCV's own Sobel, the operator the kernels are meant to be
        outputs = {"D_x": rows(cv2.Sobel(image, cv2.CV_64F, 1, 0, ksize=3)),
                   "D_y": rows(cv2.Sobel(image, cv2.CV_64F, 0, 1, ksize=3))}
    emit("EQ-2.49", {"image": rows(image), "operator": op}, outputs, EXACT)
emit("EQ-2.49", {"image": [[1, 2], [3, 4]], "operator": "roberts"}, error="operator")
emit("EQ-2.49", {"image": [[1, "NaN"], [3, 4]], "operator": "sobel"}, error="image")

# EQ-2.42, EQ-2.50: magnitude and direction of one gradient.
for du, dv in [(3.0, 4.0), (-5.0, 12.0), (0.0, 0.0), (-1.0, -0.0)]:
    emit("EQ-2.42", {"du": du, "dv": dv}, {"magnitude": math.hypot(du, dv)}, {"abs": 1e-15, "why": "one square root"})
    theta = 0.0 if du == 0 and dv == 0 else math.atan2(dv, du)
    emit("EQ-2.50", {"du": du, "dv": dv}, {"theta_rad": math.pi if theta == -math.pi else theta},
         {"abs": 1e-15, "why": "one atan2"})
emit("EQ-2.42", {"du": "NaN", "dv": 0}, error="du")
emit("EQ-2.50", {"du": 0, "dv": "NaN"}, error="dv", note="the bad component is named, not always du")
# Components whose squares overflow or underflow a double: math.hypot scales them.
for du, dv in [(1e200, 1e200), (3e-200, 4e-200), (-1.5e300, 2e300)]:
    emit("EQ-2.42", {"du": du, "dv": dv}, {"magnitude": math.hypot(du, dv)},
         {"abs": 0, "rel": 1e-15, "why": "one square root of scaled squares"})

# EQ-2.43 ... EQ-2.48: differences and kernels, by hand and by OpenCV's Gaussian kernel.
for f, u in [([0, 1, 4, 9, 16], 2), ([5, 5, 5], 1), ([1.5, -2.0, 7.25, 0.5], 2)]:
    emit("EQ-2.43", {"f": f, "u": u}, {"derivative": 0.5 * (f[u + 1] - f[u - 1])}, EXACT)
emit("EQ-2.43", {"f": [1, 2, 3], "u": 0}, error="u")
for id_, out in [("EQ-2.44", {"H_x": CENTRAL_X, "H_y": CENTRAL_Y}), ("EQ-2.45", {"H_x": PREWITT_X, "H_y": PREWITT_Y}),
                 ("EQ-2.48", {"H_x": SOBEL_X, "H_y": SOBEL_Y}),
                 ("EQ-2.47", {"H_G": rows(np.array([[1, 2, 1], [2, 4, 2], [1, 2, 1]]) / 16)})]:
    for _ in range(3):  # the kernels are constants; the protocol still wants three vectors per ID
        emit(id_, {}, {k: rows(v) for k, v in out.items()}, EXACT)
for sigma, radius in [(1.0, 1), (0.8, 2), (2.5, 4)]:
    g = cv2.getGaussianKernel(2 * radius + 1, sigma, cv2.CV_64F)
    emit("EQ-2.46", {"sigma_px": sigma, "radius_px": radius}, {"kernel": rows(g @ g.T)},
         {"abs": 1e-15, "why": "normalised exponentials; OpenCV normalises the 1D kernel, we the 2D one"})
emit("EQ-2.46", {"sigma_px": 0.0, "radius_px": 1}, error="sigma_px")
# σ ≤ 0.01 puts every off-centre weight at e^(-1/(2σ²)) ≤ e^(-5000), below the smallest double: the impulse.
for sigma in (0.01, 1e-200, 5e-324):
    emit("EQ-2.46", {"sigma_px": sigma, "radius_px": 1}, {"kernel": [[0, 0, 0], [0, 1, 0], [0, 0, 0]]},
         {"abs": 0, "why": "e^0 = 1 and weights below the smallest double, exactly"},
         note="a Gaussian narrower than a pixel is the unit impulse")


# EQ-2.51: hysteresis, by 8-connected labelling of the candidate pixels.
def hysteresis_reference(h, low, high):
    candidates = (h >= low) & (h > 0)
    labels, n = ndimage.label(candidates, structure=np.ones((3, 3)))
    strong = set(labels[(h >= high) & (h > 0)].ravel()) - {0}
    return np.isin(labels, list(strong)).astype(float)


chain = np.array([[0, 0, 0, 0, 0, 0], [0, 10, 5, 5, 20, 3], [0, 0, 0, 0, 0, 0], [2, 0, 0, 0, 0, 9]], float)
for thinned, low, high in [(chain, 4, 15), (chain, 6, 15), (rng.integers(0, 30, (6, 6)).astype(float), 8, 20)]:
    emit("EQ-2.51", {"thinned": rows(thinned), "low": low, "high": high},
         {"edges": rows(hysteresis_reference(thinned, low, high))}, EXACT)
emit("EQ-2.51", {"thinned": rows(chain), "low": 10, "high": 5}, error="high")
# A thinned magnitude is a norm: a NaN or negative pixel is refused.
emit("EQ-2.51", {"thinned": [[20, "NaN", 5]], "low": 4, "high": 15}, error="thinned")
emit("EQ-2.51", {"thinned": [[20, -1, 5]], "low": 4, "high": 15}, error="thinned")


# ALG-non-maximum-suppression: a numpy re-implementation of the spec's rule on Sobel of replicated borders.
def nms_reference(image):
    dx = cv2.Sobel(image, cv2.CV_64F, 1, 0, ksize=3, borderType=cv2.BORDER_REPLICATE)
    dy = cv2.Sobel(image, cv2.CV_64F, 0, 1, ksize=3, borderType=cv2.BORDER_REPLICATE)
    m = np.hypot(dx, dy)
    padded = np.pad(m, 1)
    out = np.zeros_like(m)
    t22, t67 = math.tan(math.pi / 8), math.tan(3 * math.pi / 8)
    for v in range(m.shape[0]):
        for u in range(m.shape[1]):
            value, ax, ay = m[v, u], abs(dx[v, u]), abs(dy[v, u])
            at = lambda dv, du: padded[v + 1 + dv, u + 1 + du]
            if value <= 0:
                continue
            if ay <= t22 * ax:
                keep = value > at(0, -1) and value >= at(0, 1)
            elif ay >= t67 * ax:
                keep = value > at(-1, 0) and value >= at(1, 0)
            else:
                s = -1 if dx[v, u] * dy[v, u] < 0 else 1
                keep = value > at(-1, -s) and value > at(1, s)
            out[v, u] = value if keep else 0
    return out


for image in [np.repeat([[10, 10, 10, 200, 200, 200]], 5, axis=0).astype(float), random_image(6, 6),
              np.fromfunction(lambda v, u: 40.0 * ((u + v) > 4), (6, 6))]:
    emit("ALG-non-maximum-suppression", {"image": rows(image)}, {"thinned": rows(nms_reference(image))}, FLOAT)

# ALG-canny: cv2.Canny (L2 gradient, no smoothing) on step images without ties.
for image, low, high in [(np.pad(np.full((6, 6), 200.0), 5, constant_values=20.0), 100, 300),
                         (np.fromfunction(lambda v, u: 30.0 + 170.0 * (u >= 7), (12, 14)), 50, 150),
                         (np.fromfunction(lambda v, u: 30.0 + 170.0 * ((u - 7) ** 2 + (v - 7) ** 2 < 16), (15, 15)), 80, 250)]:
    edges = cv2.Canny(image.astype(np.uint8), low, high, L2gradient=True) / 255
    emit("ALG-canny", {"image": rows(image), "low": low, "high": high, "smooth_binomial": False}, {"edges": rows(edges)},
         EXACT, note="cv2.Canny, L2 gradient, on an 8-bit image")
emit("ALG-canny", {"image": [[1]], "low": -1, "high": 5, "smooth_binomial": False}, error="low")


# EQ-2.52, EQ-2.53, ALG-concavity-thresholds: brute-force hull, cumulative sums, the rule in numpy.
def hull_brute_force(h):
    occupied = np.nonzero(h)[0]
    gs, ge = occupied[0], occupied[-1]
    hull = np.zeros(len(h))
    for g in range(gs, ge + 1):
        best = h[g]
        for a in range(gs, g + 1):
            for b in range(g, ge + 1):
                if a < b:
                    best = max(best, h[a] + (h[b] - h[a]) * (g - a) / (b - a))
        hull[g] = best
    return hull, gs, ge


def balance_reference(h, gs, ge):
    return np.array([h[gs:g].sum() * h[g + 1:ge + 1].sum() if gs < g < ge else 0.0 for g in range(len(h))])


def thresholds_reference(h):
    hull, gs, ge = hull_brute_force(h)
    if gs == ge:
        return {"low": 0.4 * max(ge, 1), "high": float(max(ge, 1)), "balance_at_high": 0.0, "source": "single_bin"}
    k, e = np.maximum(hull - h, 0), balance_reference(h, gs, ge)
    candidates = [g for g in range(gs + 1, ge) if k[g] > 0 and e[g] >= 0.05 * e.max()]
    if candidates:
        best, source = max(candidates, key=lambda g: (k[g], -g)), "deepest_concavity"
    else:
        best, source = int(np.searchsorted(np.cumsum(h), 0.5 * h.sum())), "median_fallback"
    return {"low": 0.4 * best, "high": float(best), "balance_at_high": float(e[best]), "source": source}


histograms = [np.array([0, 5, 1, 5, 0], float), np.array([10, 10, 100, 10, 10], float),
              np.array([0, 0, 3, 8, 2, 1, 1, 6, 9, 4, 0], float), np.array([0, 0, 7, 0], float),
              rng.integers(0, 50, 30).astype(float), np.array([1, 2, 4, 8, 16], float)]
for h in histograms:
    hull, gs, ge = hull_brute_force(h)
    emit("EQ-2.52", {"h": list(h)}, {"hull": list(hull), "k": list(np.maximum(hull - h, 0))},
         {"abs": 1e-12, "why": "linear interpolation between hull vertices"})
    emit("EQ-2.53", {"h": list(h)}, {"E": list(balance_reference(h, gs, ge))}, EXACT)
    emit("ALG-concavity-thresholds", {"h": list(h)}, thresholds_reference(h), {"abs": 1e-12, "why": "0.4 times an integer"})
emit("EQ-2.52", {"h": [0, 0, 0]}, error="h")
emit("EQ-2.53", {"h": [1, -1, 2]}, error="h")

# ALG-preprocessing-chain and ALG-image-usability, by hand.
for image, out in [(np.full((8, 8), 128.0), {"width": 4, "height": 4, "edge_pixels": 0, "low": 0.4, "high": 1.0,
                                             "usable": True}),
                   (np.zeros((8, 8)), {"width": 4, "height": 4, "edge_pixels": 0, "usable": False}),
                   (np.array([[77.0]]), {"width": 1, "height": 1, "edge_pixels": 0, "low": 0.4, "high": 1.0,
                                         "usable": True})]:
    emit("ALG-preprocessing-chain", {"image": rows(image)}, out, {"abs": 1e-15, "why": "no ridge: the single-bin rule"},
         note="derived by hand: a constant image has no gradient, so no edges and T_h = 1")
emit("ALG-preprocessing-chain", {"image": [[1.5]]}, error="image")
for image, out in [(np.zeros((4, 4)), {"usable": False, "saturated_fraction": 1.0}),
                   (np.full((4, 4), 128.0), {"usable": True, "saturated_fraction": 0.0}),
                   (np.array([[0, 255, 128, 128]], float), {"usable": True, "saturated_fraction": 0.5})]:
    emit("ALG-image-usability", {"image": rows(image)}, out, {"abs": 1e-15, "why": "a count divided by a count"})

vectors.write({
    "source": "computed independently of fovx by tools/vectors/edges_2_4.py: OpenCV filter2D, Sobel, "
              "getGaussianKernel and Canny; scipy.ndimage.label; a brute-force upper hull and numpy "
              "re-implementations of the spec's rules; the preprocessing vectors by hand",
    "generator": "tools/vectors/edges_2_4.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "scipy": scipy.__version__, "opencv": cv2.__version__},
    "spec": "spec/2.4-segmentation.md, spec/4.3-preprocessing.md"})
