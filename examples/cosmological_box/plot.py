#!/usr/bin/python3
"""Cosmological box (cosmological_box): the projected dark-matter density of the last
snapshot, and the power spectrum P(k) of every snapshot divided by a^2, which linear
theory in Einstein-de Sitter (D = a) keeps the same on large scales, while small
scales grow faster once they are nonlinear."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import h5py  # noqa: E402
import numpy as np  # noqa: E402
import sphs_analysis as sa  # noqa: E402

parser = sa.standard_arguments(__doc__, "cosmological_box.png")
args = parser.parse_args()
plt = sa.setup_matplotlib()


def read(path):
    with h5py.File(path, "r") as f:
        a = float(np.ravel(f["Header"].attrs["Scale-factor"])[0])
        L = float(np.ravel(f["Header"].attrs["BoxSize"])[0])
        return a, L, f["PartType1/Coordinates"][:]


def cic_density(x, L, n):
    rho = np.zeros((n, n, n))
    s = x / L * n - 0.5
    i0 = np.floor(s).astype(int)
    w1 = s - i0
    for d in np.ndindex(2, 2, 2):
        w = np.prod([np.where(d[c], w1[:, c], 1 - w1[:, c]) for c in range(3)], axis=0)
        np.add.at(rho, tuple((i0[:, c] + d[c]) % n for c in range(3)), w)
    return rho / rho.mean() - 1


def power_spectrum(delta, L):
    n = delta.shape[0]
    dk = np.fft.rfftn(delta) / n**3
    k1 = 2 * np.pi * np.fft.fftfreq(n, L / n)
    kz = 2 * np.pi * np.fft.rfftfreq(n, L / n)
    k = np.sqrt(k1[:, None, None] ** 2 + k1[None, :, None] ** 2 + kz[None, None, :] ** 2)
    edges = 2 * np.pi / L * (np.arange(1, n // 2 + 1) - 0.5)
    which = np.digitize(k.ravel(), edges)
    p = (np.abs(dk) ** 2).ravel() * L**3
    out_k, out_p = [], []
    for b in range(1, len(edges)):
        m = which == b
        if m.any():
            out_k.append(k.ravel()[m].mean())
            out_p.append(p[m].mean())
    return np.array(out_k), np.array(out_p)


files = sa.pick_snapshots(args.snapshot)
fig, ax = plt.subplots(1, 2, figsize=(11, 4.6))
scale_factors = []
for path in files:  # a, L, x stay those of the last snapshot
    a, L, x = read(path)
    scale_factors.append(a)
    n = 2 * round(len(x) ** (1 / 3))
    k, p = power_spectrum(cic_density(x, L, n), L)
    ax[1].loglog(k, p / a**2, label=f"a = {a:.3g}")
image, _, _ = np.histogram2d(x[:, 0], x[:, 1], bins=128, range=[[0, L], [0, L]])
ax[0].imshow(np.log10(1 + image.T), origin="lower", extent=[0, L, 0, L], cmap="magma")
ax[0].set_title(f"projected dark matter, a = {a:.3g} (z = {1 / a - 1:.3g})")
ax[0].set_xlabel("x [comoving length]")
ax[0].set_ylabel("y")
ax[1].set_xlabel("k [1 / comoving length]")
ax[1].set_ylabel("P(k) / a^2")
ax[1].set_title("power spectrum over linear growth (EdS: D = a)")
ax[1].legend(fontsize=8)
fig.tight_layout()
fig.savefig(args.output, dpi=120)
print(f"wrote {args.output} ({len(files)} snapshots, a = {scale_factors[0]:.3g} to {a:.3g})")
