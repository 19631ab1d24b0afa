"""The runsafe Python package against the CLI (the reference): same numbers, bit for bit."""
import json
import math
import os

import numpy as np
import pytest

import runsafe

KOBE = "data/records/kobe1995_jma_kobe_ns/kob.ns"
KOBE_SHA = "23301e9ec6111d21a61017b97bbdccf942237a2e85895651e3ab749db13d2b3e"


@pytest.mark.parametrize("args", [
    dict(teq=0.8, ground="G3", level="L1"),
    dict(teq=1.2, ground="G5"),
    dict(teq=0.45, ground="G2", edition="rtri-1999-si-sinusoid"),
    dict(teq=0.8, ground="G3", edition="rtri-2006-pv-alternative"),
    dict(teq=3.0, ground="G3"),  # outside the validity range: not applicable
    dict(teq=0.8, ground="g3", level="l1"),  # ids match without regard to case (the trace says G3, L1)
])
def test_check_equals_cli_trace_bit_for_bit(cli, tmp, args):
    out = tmp / "trace.json"
    cmd = ["check", "--teq", repr(args["teq"]), "--ground", args["ground"], "--json", out, "-q"]
    if "level" in args:
        cmd += ["--level", args["level"]]
    if "edition" in args:
        cmd += ["--edition", args["edition"]]
    p = cli(*cmd, ok=(0, 1, 2))
    r = runsafe.check(**args)
    text = out.read_text()
    assert r.to_json() == text                      # the same bytes
    t = json.loads(text)
    assert r.trace == t
    assert r.exit_code == p.returncode
    v = t["verdict"]
    assert r.verdict == v["status"]
    # floats compared exactly (json round-trips doubles), not to a tolerance
    for k in ("response", "limit", "utilisation", "margin"):
        assert getattr(r, k) == v.get(k, 0.0), k
    assert r.unit == v.get("unit", "")
    assert r.message == v["message"]
    assert r.data_status["limit"] == t["data_status"]["edition"]
    assert r.data_status["ground"] == t["data_status"].get("ground_class")
    assert r.indicative == v.get("indicative", False)
    assert r.edition == t["request"]["edition"]
    assert r.vehicle == t["edition"].get("vehicle")  # the car behind the limit (issue 21)
    assert t["request"]["ground_class"] == args["ground"].upper()
    assert r.motions == t.get("motions", [])
    if r.verdict in ("pass", "fail"):
        best = max(t["motions"], key=lambda m: m["response"])
        assert r.governing_motion == best["label"]
        assert r.response == best["response"]       # combination max


def test_user_motion_equals_cli(cli, tmp, src):
    out = tmp / "trace.json"
    cli("check", "--teq", "0.8", "--motion", src / KOBE, "--motion-units", "gal", "--json", out, "-q", ok=(0, 1))
    rec = runsafe.read_record(src / KOBE, units="gal")
    r1 = runsafe.check(teq=0.8, motion=rec)
    r2 = runsafe.check(teq=0.8, motion=src / KOBE, motion_units="gal")
    assert r1.to_json() == out.read_text() == r2.to_json()
    assert r1.trace["request"]["user_motion"] is True
    assert r1.data_status["ground"] is None


def test_engine_options_and_listing(src):
    e = runsafe.Engine(provisions_dir=src / "provisions", ground_dir=src / "ground_classes", plugins="builtin")
    r = e.assess(0.8, ground="G3")
    assert r.trace["plugin"]["builtin"] is True
    eds = {d["id"]: d for d in e.editions()}
    assert e.default_edition in eds and eds[e.default_edition]["default"]
    assert eds["rtri-2006-pv-alternative"]["index"] == "PV"
    assert eds["rtri-2006-si-design-japanese-type"]["vehicle"] == "multibody 1.1.0 (shinkansen-200-type)"
    assert eds["rtri-2006-si-envelope"]["vehicle"] == "rigid-rocking 1.0.0"
    jt = e.assess(0.8, ground="G3", edition="rtri-2006-si-design-japanese-type")
    assert jt.vehicle == "multibody 1.1.0 (shinkansen-200-type)" == jt.trace["edition"]["vehicle"]
    # The car's calibration label where the verdict is read, as check prints it (the edition's title).
    assert jt.edition_title == jt.trace["edition"]["title"]
    assert "calibrated to published behaviour, not a manufacturer's data" in jt.edition_title
    assert {d["id"] for d in runsafe.editions()} == set(eds)
    g = {d["id"]: d for d in runsafe.ground_classes()}
    assert {"G0", "G3", "G5"} <= set(g)
    assert "L1" in [lv["id"] for lv in g["G3"]["levels"]]
    # the same verdict numbers whichever plugin source evaluates them
    assert r.response == runsafe.check(teq=0.8, ground="G3").response


def test_spectrum_and_si_equal_cli(cli, src):
    j = json.loads(cli("spectrum", src / KOBE, "--motion-units", "gal", "--json").stdout)
    rec = runsafe.read_record(src / KOBE, units="gal")
    # the default is the check's SI (the CLI's first, which test_cli_spectrum ties to the kernel's
    # response evaluator bit for bit), Housner and jp-si by name
    head = runsafe.si(rec)
    assert head.value == j["si"][0]["value"] and head.name == j["si"][0]["name"] == "edition"
    assert head.unit == "cm/s" and head.definition == j["si"][0]["definition"]["text"]
    assert runsafe.si(rec, definition="edition", edition=j["si"][0]["edition"]).value == head.value
    assert runsafe.si(rec, definition="housner").value == j["si"][1]["value"]
    assert runsafe.si(rec, definition="jp-si").value == j["si"][2]["value"]
    user = runsafe.si(rec, definition=dict(spectrum="PSV", damping=0.05, t1=0.1, t2=2.5, step=0.01,
                                           normalisation="none"))
    assert user.value == j["si"][3]["value"] and user.unit == j["si"][3]["unit"]
    assert rec.pga * 100.0 == j["pga"]["value"]
    assert rec.metadata["sha256"] == j["motion"]["sha256"] == KOBE_SHA


def test_spectrum_numpy_in_out_matches_kernel(cli, src, tmp):
    rec = runsafe.read_record(src / KOBE, units="gal")
    s = runsafe.spectrum(rec)
    assert isinstance(s.psv, np.ndarray) and s.periods.shape == s.psv.shape == (241,)
    # numpy in: the same samples as an array (m/s²) give the same spectrum, bit for bit; in gal
    # (converted back and forth) to the last bits
    s2 = runsafe.spectrum(rec.samples, rec.dt, units="m/s2")
    assert np.array_equal(s.sd, s2.sd) and np.array_equal(s.sa, s2.sa)
    s3 = runsafe.spectrum(rec.samples_in("gal"), rec.dt, units="gal")
    np.testing.assert_allclose(s3.sd, s.sd, rtol=1e-13)
    # the CLI's CSV of the same spectrum (printed to 10 significant digits)
    csv = tmp / "s.csv"
    cli("spectrum", src / KOBE, "--motion-units", "gal", "--csv", csv)
    rows = np.loadtxt(csv, delimiter=",", comments="#", skiprows=2)
    assert np.allclose(rows[:, 0], s.periods, rtol=0, atol=5e-5)
    for col, name in enumerate(["sd", "sv", "psv", "psa", "sa"], start=1):
        np.testing.assert_allclose(getattr(s, name), rows[:, col], rtol=1e-9, err_msg=name)
    # the kernel's relations: PSV = ω·SD, PSA = ω²·SD, and Housner SI = trapezoid of PSV
    w = 2 * math.pi / s.periods
    np.testing.assert_allclose(s.psv, w * s.sd, rtol=1e-12)
    np.testing.assert_allclose(s.psa, w * w * s.sd, rtol=1e-12)
    trap = float(np.sum((s.psv[1:] + s.psv[:-1]) * 0.5 * 0.01))
    assert runsafe.si(rec, definition="housner").value_si == pytest.approx(trap, rel=1e-12)
    assert runsafe.si(rec).value_si == pytest.approx(trap / 2.4, rel=1e-12)  # the editions' c = 1/(2.5-0.1)
    # custom periods and damping
    s4 = runsafe.spectrum(rec, periods=[0.5, 1.0], damping=0.2)
    assert s4.damping == 0.2 and list(s4.periods) == [0.5, 1.0] and s4.sd[1] < s.sd[90]


def test_read_record_shipped(src):
    rec = runsafe.read_record(src / KOBE, units="gal")
    lines = [l for l in (src / KOBE).read_text().splitlines() if l.strip()]
    assert len(rec) == len(lines)
    assert rec.dt == pytest.approx(0.02)
    first = float(lines[0].split()[1])
    assert rec.samples[0] == first * 0.01           # gal → m/s²
    assert rec.samples_in("gal")[0] == pytest.approx(first, rel=1e-15)
    md = rec.metadata
    assert md["format"] == "plain" and md["unit"] == "gal" and md["sha256"] == KOBE_SHA
    at2 = runsafe.read_record(src / "data/records/elcentro1940_rsn6_peer" /
                              next(p.name for p in (src / "data/records/elcentro1940_rsn6_peer").iterdir()
                                   if p.suffix == ".AT2"))
    assert at2.metadata["format"] == "peer-at2" and at2.metadata["unit"] == "g"
    assert "peer-at2" in runsafe.record_formats()


def test_errors_are_exceptions_with_the_kernel_message(cli, src, tmp):
    p = cli("check", "--teq", "0.8", "--ground", "G9", ok=(3,))
    with pytest.raises(runsafe.Error) as e:
        runsafe.check(teq=0.8, ground="G9")
    assert str(e.value) in p.stderr                  # the kernel's message, as the CLI prints it
    assert e.value.result.verdict == "error"
    assert "G9" in str(e.value)
    # A typo of an edition id: the nearest id, the kernel's message as the CLI prints it.
    p = cli("check", "--teq", "0.8", "--ground", "G3", "--edition", "rtri-2006-si-desgin-multibody", ok=(3,))
    with pytest.raises(runsafe.Error) as e:
        runsafe.check(teq=0.8, ground="G3", edition="rtri-2006-si-desgin-multibody")
    assert "(did you mean rtri-2006-si-design-multibody? known: " in str(e.value)
    assert str(e.value) in p.stderr
    with pytest.raises(runsafe.Error, match="period"):
        runsafe.check(teq=-1, ground="G3")
    with pytest.raises(runsafe.Error, match="ground"):
        runsafe.check(teq=0.8)
    plain = tmp / "acc.txt"
    plain.write_text("0.01\n0.02\n-0.03\n" * 50)
    with pytest.raises(runsafe.Error, match="time step"):
        runsafe.read_record(plain, units="gal")
    with pytest.raises(runsafe.InputError):
        runsafe.read_record(tmp / "missing.at2")
    with pytest.raises(runsafe.Error, match="finite|NaN|nan"):
        runsafe.Record([0.0, float("nan"), 1.0], 0.01, units="gal")
    with pytest.raises(runsafe.Error, match="unit"):
        runsafe.Record([0.0, 1.0], 0.01, units="furlongs")
    with pytest.raises(runsafe.Error, match="units"):
        runsafe.spectrum(np.zeros(10), 0.01)
    with pytest.raises(runsafe.Error, match="normalisation"):
        runsafe.si(np.zeros(10) + 1, 0.01, units="gal", definition={"normalisation": "x"})
    assert issubclass(runsafe.InputError, runsafe.Error)


def test_slips_a_cast_would_hide_are_refused(src):
    # teq=True is not 1 s; complex samples are not silently made real; a damping of 5 (for 5 %)
    # is a slip; a period step of 1e-300 is not a finer integral; a string of plugin dirs is not
    # a list of one-character directories (reliability review, minor items).
    rec = runsafe.read_record(os.path.join(src, "data/records/elcentro1940_ns_jp/ELCNNS.OUT"), units="gal")
    for bad in (True, False, np.bool_(True)):
        with pytest.raises(runsafe.Error, match="teq: expected a period"):
            runsafe.check(teq=bad, ground="G3")
    with pytest.raises(runsafe.Error, match="complex"):
        runsafe.Record(np.array([0.0, 1.0 + 2.0j, 0.5]), 0.01, units="gal")
    with pytest.raises(runsafe.Error, match="complex"):
        runsafe.spectrum(np.array([0.0, 1.0j, 0.5] * 10), 0.01, units="gal")
    with pytest.raises(runsafe.Error, match="expected numbers"):
        runsafe.Record(np.array([True, False, True]), 0.01, units="gal")
    with pytest.raises(runsafe.Error, match="dt: expected a number"):
        runsafe.Record([0.0, 1.0, 0.5], True, units="gal")
    for d in (5, 1.0, -0.01, float("nan")):
        with pytest.raises(runsafe.Error, match=r"damping.*\[0, 1\)"):
            runsafe.spectrum(rec, damping=d)
    assert runsafe.spectrum(rec, damping=0.2).damping == 0.2
    with pytest.raises(runsafe.Error, match=r"damping.*\[0, 1\)"):
        runsafe.si(rec, definition={"damping": 5})
    with pytest.raises(runsafe.Error, match="more than the 1000000 allowed"):
        runsafe.si(rec, definition={"step": 1e-300})
    with pytest.raises(runsafe.Error, match="plugin_dirs: expected a list of directories"):
        runsafe.Engine(plugin_dirs="abc")
    with pytest.raises(runsafe.Error, match="plugin_dirs: expected a list of directories"):
        runsafe.batch_block(os.path.join(src, "README.md"), 0, 1, plugin_dirs="abc")


def test_an_array_as_teq_is_described_not_echoed():
    # usability review 2026-12-24 §3.1: the whole array was in the message.
    teqs = np.linspace(0.1, 2.5, 49)
    with pytest.raises(runsafe.Error) as e:
        runsafe.check(teq=teqs, ground="G3")
    msg = str(e.value)
    assert msg.startswith("teq: expected a period in s > 0, got ndarray of 49 values")
    assert "0.15" not in msg and len(msg) < 200
    with pytest.raises(runsafe.Error, match=r"got list of 2 values"):
        runsafe.check(teq=[0.8, 0.9], ground="G3")
    with pytest.raises(runsafe.Error, match=r"got 'xxxx.*\.\.\.$"):
        runsafe.check(teq="x" * 100, ground="G3")
