#!/usr/bin/env python3
"""GOES 8 through the Glint service: simulate the demo scenario (tumbling GOES 8 seen from
Magdalena Ridge, 1 h at 5 s cadence), compute an astropy Lomb–Scargle periodogram of the V
magnitudes and plot the curve and the periodogram with matplotlib.

    glint serve &                                   # http://127.0.0.1:8080
    python examples/goes8_periodogram.py [--url URL] [--out goes8.png]

Needs astropy and matplotlib (pip install ./clients/python[example]). GLINT_API_TOKEN is used
when set.
"""
import argparse
import json
import os

import numpy as np

from glint_client import GlintClient

HERE = os.path.dirname(os.path.abspath(__file__))
DEMO = os.path.join(HERE, "..", "..", "..", "assets", "scenarios", "demo.json")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--url", default="http://127.0.0.1:8080")
    ap.add_argument("--scenario", default=DEMO)
    ap.add_argument("--out", default="goes8_periodogram.png")
    a = ap.parse_args()

    from astropy.timeseries import LombScargle  # optional dependencies, imported when used
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(a.scenario) as f:
        scenario = json.load(f)
    client = GlintClient(a.url, token=os.environ.get("GLINT_API_TOKEN"))
    curve = client.simulate(scenario, progress=True)
    t, mag = curve["t_s"], curve["mag_V"]
    ok = np.isfinite(mag)  # unobservable epochs have no magnitude
    t, mag, sigma = t[ok], mag[ok], curve["mag_V_sigma"][ok]

    freq = np.linspace(1 / 1800.0, 1 / 20.0, 20000)  # periods 20 s .. 30 min
    power = LombScargle(t, mag, sigma).power(freq)
    best = 1 / freq[np.argmax(power)]
    print(f"{ok.sum()} observable epochs; strongest Lomb-Scargle period {best:.1f} s "
          f"(the scenario's P_phi is {scenario['attitude']['elements'].get('p_phi_s', float('nan'))} s; a body with "
          "two similar faces peaks twice per turn, so P_phi/2 is common)")

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7))
    ax1.errorbar(t / 60, mag, sigma, fmt=".", ms=3)
    ax1.invert_yaxis()
    ax1.set(xlabel="t [min]", ylabel="V [mag]", title=scenario.get("name", "GOES 8"))
    ax2.plot(1 / freq, power)
    ax2.axvline(best, ls="--", c="k")
    ax2.set(xscale="log", xlabel="period [s]", ylabel="Lomb–Scargle power")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
