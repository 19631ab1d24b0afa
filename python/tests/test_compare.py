"""Engine.compare: ``runsafe compare --all`` from Python, its rows' words in ``lang`` (English by
default, Japanese as ``compare --lang ja`` and ``/api/compare``'s ``lang``), the traces the CLI's in
both languages."""
import json

import pytest

import runsafe


@pytest.fixture(scope="module")
def engine():
    return runsafe.Engine(plugins="builtin")


def test_compare_rows_in_english_by_default_and_the_traces_are_the_clis(engine, cli, tmp):
    rows = engine.compare(0.8, ground="G3")
    out = tmp / "compare.json"
    cli("compare", "--all", "--ground", "G3", "--teq", "0.8", "--builtin-plugins", "--json", out, ok=(0, 1, 2))
    traces = json.loads(out.read_text())
    assert [r["edition"] for r in rows] == [t["request"]["edition"] for t in traces]
    assert [r["trace"] for r in rows] == traces
    by_id = {r["edition"]: r for r in rows}
    default = by_id["rtri-2006-si-design-multibody"]
    assert default["status"] == "pass" and default["verdict"] == "PASS"
    assert default["headline"].startswith("PASS — indicative: limit derived by runsafe")
    assert default["comparison"] == "SI = 113.1 cm/s <= SI_L = 176.7 cm/s"
    assert "合格" not in json.dumps(rows, ensure_ascii=False)


def test_compare_lang_ja_gives_the_japanese_words_and_the_same_traces(engine):
    en = engine.compare(0.8, ground="G3", level="L1")
    ja = engine.compare(0.8, ground="G3", level="L1", lang="ja")
    assert [r["trace"] for r in ja] == [r["trace"] for r in en]
    default = {r["edition"]: r for r in ja}["rtri-2006-si-design-multibody"]
    assert default["status"] == "pass"  # the status id stays as it is; its word is Japanese
    assert default["verdict"] == "合格"
    assert default["headline"].startswith("合格 — 参考値")
    assert default["edition_title"].endswith("（runsafe による訳）")
    assert all("(英語)" not in x for x in default["indicative_reasons"])
    # A not-applicable row (T_eq outside the editions' range): its message by the catalogue.
    na = [r for r in engine.compare(5.0, ground="G3", lang="ja") if r["status"] == "not_applicable"]
    assert na and all(r["message"] and "(英語)" not in r["message"] for r in na)


def test_compare_refuses_a_bad_language_period_or_ground(engine):
    with pytest.raises(runsafe.Error, match="lang: expected 'en' or 'ja', got 'de'"):
        engine.compare(0.8, ground="G3", lang="de")
    with pytest.raises(runsafe.Error, match="teq: expected a period in s > 0"):
        engine.compare(-1, ground="G3")
    with pytest.raises(runsafe.Error, match="give ground='G3'"):
        engine.compare(0.8, ground="")


def test_module_compare_is_the_default_engines(engine):
    ja = runsafe.compare(0.8, ground="G3", lang="ja")
    assert [r["verdict"] for r in ja] == [r["verdict"] for r in engine.compare(0.8, ground="G3", lang="ja")]
    assert runsafe.compare(0.8, ground="G3")[0]["verdict"] in ("PASS", "FAIL", "NOT APPLICABLE")
