"""Path tracing against SPPM on the caustic scene: relMSE against seconds, from Python.

    python examples/python/converge_caustic.py [--budget SECONDS] [-o converge-caustic.png]

Needs the module (`pip install .`) and matplotlib. Each integrator renders at 1, 2, 4, ... spp
until its budget is spent (the series `radiant converge` measures); the plot shows the error
of each render against the time it took, on log axes, where an unbiased estimator's error
falls as 1/time.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import radiant  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--budget", type=float, default=12, help="seconds per integrator")
    ap.add_argument("-o", "--output", default="converge-caustic.png")
    args = ap.parse_args()

    scene = radiant.load_file(ROOT / "scenes/validation/caustic.xml")
    refs = ROOT / "scenes/refs"
    series = radiant.converge(scene, refs / "caustic.exr", refs / "caustic-var.exr",
                              integrators=["path", "sppm"], budget=args.budget)

    fig, ax = plt.subplots(figsize=(6, 4))
    for name, s in series.items():
        ax.loglog(s.seconds, s.relmse, "o-", label=name)
        for t, e, n in zip(s.seconds, s.relmse, s.spp):
            ax.annotate(str(n), (t, e), fontsize=7, textcoords="offset points", xytext=(3, 3))
        print(f"{name:6s} " + "  ".join(f"{n} spp {t:.2f} s {e:.3g}"
                                         for n, t, e in zip(s.spp, s.seconds, s.relmse)))
    ax.set_xlabel("seconds")
    ax.set_ylabel("relMSE (reference noise subtracted)")
    ax.set_title("caustic: path vs SPPM (labels: spp)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
