"""dataset-stats: word types, and the comparison with a real R2R file (--compare)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from vlncl.cli import main
from vlncl.data.stats import compare_language, dataset_stats

R2R_SAMPLE = Path(__file__).resolve().parents[2].parent / "shared" / "r2r-sample"


def _types(texts):
    return len({w for t in texts for w in re.findall(r"[a-z0-9]+(?:'[a-z]+)?", t.lower())})


def test_word_types_and_lengths_per_split(tiny_data):
    st = dataset_stats(tiny_data)
    for sp, s in st["splits"].items():
        texts = [t for e in json.loads((tiny_data / f"R2R_{sp}.json").read_text()) for t in e["instructions"]]
        assert s["word_types"] == _types(texts), sp
        assert s["mean_words"] == pytest.approx(sum(len(t.split()) for t in texts) / len(texts))


def test_compare_with_a_reference_file(tiny_data, tmp_path, capsys):
    ref = tmp_path / "R2R_ref.json"
    texts = ["Walk past the stairs and turn left.", "Go down the stairs, then wait by the door.", "Turn left."]
    ref.write_text(json.dumps([{"path_id": 1, "instructions": texts}]))
    cmp = compare_language(tiny_data, ref)
    r = cmp["reference"]
    assert r["instructions"] == 3 and r["word_types"] == _types(texts)
    assert r["mean_words"] == pytest.approx((7 + 9 + 2) / 3)
    top = dict(r["top_bigrams"])
    assert top["the stairs"] == pytest.approx(100 * 2 / 15, abs=0.01)  # 6 + 8 + 1 bigrams, "the stairs" twice
    assert main(["dataset-stats", str(tiny_data), "--out", str(tmp_path / "s.png"), "--compare", str(ref)]) == 0
    out = capsys.readouterr().out
    assert "R2R_ref.json" in out and "top bigrams" in out and "of the top 20 bigrams are shared" in out
    assert (tmp_path / "s.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("content, field", [("{}", "expected a list"), ('[{"path_id": 1}]', "instructions"),
                                            ('[{"instructions": "walk"}]', "instructions"), ("[]", "no episodes")])
def test_compare_refuses_a_bad_reference(tiny_data, tmp_path, capsys, content, field):
    ref = tmp_path / "ref.json"
    ref.write_text(content)
    assert main(["dataset-stats", str(tiny_data), "--out", str(tmp_path / "s.png"), "--compare", str(ref)]) == 2
    err = capsys.readouterr().err
    assert "ref.json" in err and field in err and "Traceback" not in err
    assert not (tmp_path / "s.png").exists()


def test_compare_with_real_r2r(tiny_data):
    if not R2R_SAMPLE.is_dir():
        pytest.skip(f"{R2R_SAMPLE} is absent: the real-R2R sample lives in ../shared (not shipped with the repo)")
    cmp = compare_language(tiny_data, R2R_SAMPLE / "R2R_train.json")
    eps = json.loads((R2R_SAMPLE / "R2R_train.json").read_text())
    texts = [t for e in eps for t in e["instructions"]]
    assert cmp["reference"]["instructions"] == len(texts)
    assert cmp["reference"]["word_types"] == _types(texts)
    assert 20 <= cmp["reference"]["mean_words"] <= 35  # R2R's instructions average about 29 words
