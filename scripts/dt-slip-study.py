#!/usr/bin/env python3
"""Time-step slips that no header can catch (issue 23 item 1): how well does a record's own time
scale tell a slipped DT from the true one?

For every real record of data/records and (when present) ../shared/records, at its true time step
and at 1/2, 1/5 and 1/10 of it (the slips that lower the response: the unsafe side), this measures
four time scales of the samples:

  Tm    mean period, sum C(f)^2/f / sum C(f)^2 over f >= 0.1 Hz (the kernel's record_mean_period:
        C the Fourier amplitude of the zero-padded record, no 20 Hz cap)
  Tp    predominant period: the period of the largest 5 % pseudo-acceleration, 0.02-5 s
  D595  significant duration, 5 %-95 % of the Arias intensity
  Tm*D  the product (a slip of k divides it by k^2)

Every one of them is a time and a slip of k divides it by k (the product by k^2): a record read
at the wrong dt is the true record with its time axis stretched, and nothing that is invariant
under that stretch (the spectrum's shape relative to Nyquist) can tell. A rule "flag below a
threshold" therefore catches a k-slip of exactly the records whose true value lies below k times
the threshold; this script prints, per candidate, the real records' range, the threshold with no
false positive on them, and the detection rate at each slip.

Usage (Debian python3 with numpy): PYTHONPATH=build/python python3 scripts/dt-slip-study.py [--table]
"""
import math
import os
import sys

import numpy as np

import runsafe

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.join(ROOT, "..", "shared", "records")

# (directory, file, units for a file that does not state them, component)
RECORDS = [
    ("chinohills2008_peer_ngawest2", "RSN8883_14383980_13849090.AT2", None, ""),
    ("chinohills2008_peer_ngawest2", "RSN8883_14383980_13849360.AT2", None, ""),
    ("chinohills2008_peer_ngawest2", "RSN8884_14383980_13873090.AT2", None, ""),
    ("chinohills2008_peer_ngawest2", "RSN8884_14383980_13873360.AT2", None, ""),
    ("cosmos_v2_anchorage2018_akbmr", "AKBMR--n.1000hyfh.BNZ.--.acc.V2c", None, ""),
    ("elcentro1940_rsn6_peer", "RSN6_IMPVALL.I_I-ELC180-hor1.AT2", None, ""),
    ("elcentro1940_rsn6_peer", "RSN6_IMPVALL.I_I-ELC270-hor2.AT2", None, ""),
    ("jmacsv_kumamoto2016_uki", "Q4149CF2.csv", None, "NS"),
    ("jmacsv_kumamoto2016_uki", "Q4149CF2.csv", None, "EW"),
    ("jmacsv_kumamoto2016_uki", "Q4149CF2.csv", None, "UD"),
    ("jmacsv_tottori2000_yonago", "AA06EA01.csv", None, "NS"),
    ("jmacsv_tottori2000_yonago", "AA06EA01.csv", None, "EW"),
    ("jmacsv_tottori2000_yonago", "AA06EA01.csv", None, "UD"),
    ("kobe1995_nishiakashi_090_peer", "NIS090.AT2", None, ""),
    ("elcentro1940_ns_jp", "ELCNNS.OUT", "gal", ""),
    ("eqsig_test_motion", "test_motion_dt0p01.txt", "m/s^2", ""),
    ("kobe1995_jma_kobe_ns", "kob.ns", "gal", ""),
    ("kobe1995_jr_nishiakashi_ns", "nisiakas.NS", "gal", ""),
    ("kobe1995_jr_takarazuka_ns", "takarazu.NS", "gal", ""),
    ("kobe1995_jr_takatori_ns", "takatori.NS", "gal", ""),
    ("kobe1995_osakagas_fukiai_ns", "G_FUKIAI.ns", "gal", ""),
    ("tokachioki1968_hachinohe_ns", "HACHNS.dat", "gal", ""),
]
SHARED_ONLY = [
    ("knet_aomori2018_aom008", "AOM0081801241951.EW", None, ""),
    ("knet_aomori2018_aom008", "AOM0081801241951.NS", None, ""),
    ("knet_aomori2018_aom008", "AOM0081801241951.UD", None, ""),
    ("knet_obspy_akt013_1996", "test.knet", None, ""),
    ("kiknet_tohoku2011_tkyh12", "TKYH121103111446.EW2", None, ""),
    ("kiknet_tohoku2011_tkyh12", "TKYH121103111446.NS2", None, ""),
    ("kiknet_tohoku2011_tkyh12", "TKYH121103111446.UD2", None, ""),
    ("northridge1994_rsn1044_peer", "RSN1044_DirRot2.AT2", None, ""),
    ("kobe1995_takatori_090_peer", "Kobe_1995_TAK-090.csv", None, ""),
    ("chichi1999_tcu068_ew", "Chi-Chi_1999_TCU068-090.csv", None, ""),
    ("elcentro1940_ns_osm", "elcentro_NS_full.dat", "g", ""),
    ("elcentro1940_ns_osm", "elcentro_NS_trunc.dat", "m/s^2", ""),
]
SLIPS = (2, 5, 10)
PERIODS = np.exp(np.linspace(math.log(0.02), math.log(5.0), 120))


def mean_period(a, dt):
    n = 1 << max(1, (len(a) - 1).bit_length())
    c = np.abs(np.fft.rfft(a, n)) * dt
    f = np.arange(len(c)) / (n * dt)
    keep = f >= 0.1
    c2 = c[keep] ** 2
    return float(np.sum(c2 / f[keep]) / np.sum(c2))


def predominant_period(a, dt):
    s = runsafe.spectrum(a, dt, units="gal", periods=PERIODS)
    return float(PERIODS[int(np.argmax(s.psa))])


def d595(a, dt):
    ia = np.cumsum(a * a) * dt
    ia /= ia[-1]
    return float((np.searchsorted(ia, 0.95) - np.searchsorted(ia, 0.05)) * dt)


FEATURES = {
    "Tm": lambda a, dt: mean_period(a, dt),
    "Tp": lambda a, dt: predominant_period(a, dt),
    "D595": lambda a, dt: d595(a, dt),
    "Tm*D": lambda a, dt: mean_period(a, dt) * d595(a, dt),
}


def records():
    out = []
    for d, f, u, comp in RECORDS + (SHARED_ONLY if os.path.isdir(SHARED) else []):
        base = os.path.join(ROOT, "data", "records", d, f)
        path = base if os.path.exists(base) else os.path.join(SHARED, d, f)
        r = runsafe.read_record(path, units=u, component=comp)
        out.append((f"{d}/{f}" + (f" {comp}" if comp else ""), r.samples, r.dt))
    return out


def main():
    table = "--table" in sys.argv
    recs = records()
    values = {}  # feature -> list of (name, value at true dt, {k: value at dt/k, None when dt/k < 0.001})
    for name, a, dt in recs:
        for feat, fn in FEATURES.items():
            true = fn(a, dt)
            slipped = {k: (fn(a, dt / k) if dt / k >= 0.001 else None) for k in SLIPS}
            values.setdefault(feat, []).append((name, dt, true, slipped))
    print(f"{len(recs)} real records (components)")
    if table:
        print("\n| record | dt s | Tm s | Tp s | D5-95 s |")
        print("|---|---:|---:|---:|---:|")
        for i, (name, a, dt) in enumerate(recs):
            print(f"| {name} | {dt:g} | {values['Tm'][i][2]:.3f} | {values['Tp'][i][2]:.3f} | "
                  f"{values['D595'][i][2]:.1f} |")
    print("\n| rule | real records: range | threshold (no real record below) | spread max/min | "
          "caught at 2x | 5x | 10x |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for feat, rows in values.items():
        trues = [t for _, _, t, _ in rows]
        lo, hi = min(trues), max(trues)
        thresholds = {"Tm": [0.15, 0.18, 0.2], "Tp": [0.9 * lo], "D595": [0.9 * lo], "Tm*D": [1.0, 1.5, 0.9 * lo]}[feat]
        for th in thresholds:
            fp = sum(t < th for t in trues)
            cells = []
            for k in SLIPS:
                tested = [s[k] for _, _, _, s in rows if s[k] is not None]
                caught = sum(v < th for v in tested)
                cells.append(f"{caught}/{len(tested)} ({100.0 * caught / len(tested):.0f} %)")
            print(f"| {feat} < {th:.3g} | {lo:.3g}-{hi:.3g} | {th:.3g} ({fp} false) | {hi / lo:.1f} | "
                  + " | ".join(cells) + " |")
    # The rules shipped together: Tm < 0.15 s refused, Tm < 0.18 s or Tm*D5-95 < 1.5 s^2 warned.
    cells = []
    for k in SLIPS:
        tested = [(tm[3][k], td[3][k]) for tm, td in zip(values["Tm"], values["Tm*D"]) if tm[3][k] is not None]
        caught = sum(a < 0.18 or b < 1.5 for a, b in tested)
        cells.append(f"{caught}/{len(tested)} ({100.0 * caught / len(tested):.0f} %)")
    fp = sum(tm[2] < 0.18 or td[2] < 1.5 for tm, td in zip(values["Tm"], values["Tm*D"]))
    print(f"| Tm < 0.18 or Tm*D < 1.5 | | ({fp} false) | | " + " | ".join(cells) + " |")
    if table:
        for k in SLIPS:
            missed = [tm[0] for tm, td in zip(values["Tm"], values["Tm*D"])
                      if tm[3][k] is not None and not (tm[3][k] < 0.18 or td[3][k] < 1.5)]
            print(f"not caught at {k}x: " + (", ".join(missed) or "none"))


if __name__ == "__main__":
    main()
