"""The encoder is the pretrained network: its own ImageNet head names the tiny set's clearest pieces.

Aimed views of the wardrobes, toilets, sinks (vanity and kitchen), dining tables and bookshelves of the
committed tiny set, rendered at the network's 224 px, must be named by an ImageNet equivalent in the
top 5. On tiny-v2 the right network names 22 of 22; the Swish-wired one with ImageNet mean/std
(encoder version 1) names 0 of 22.
"""

from __future__ import annotations

import pytest

from helpers import ASSETS
from vlncl.features.recognition import IMAGENET_EQUIVALENTS, aimed_views, classify, summarise

pytestmark = pytest.mark.render
CLEAREST = ("wardrobe", "toilet", "sink", "dining_table", "bookshelf")


@pytest.fixture(scope="module")
def sightings(tiny_dir):
    out = []
    for sid in (tiny_dir / "scenes.txt").read_text().split():
        out += aimed_views(tiny_dir / sid, resolution=224)
    return out


def test_clearest_pieces_are_named(sightings, encoder):
    classify(sightings, encoder)
    clear = [x for x in sightings if x.category in CLEAREST and x.image is not None]
    assert {x.category for x in clear} == set(CLEAREST)
    hits = [x for x in clear if x.hit(5)]
    assert len(hits) >= 0.7 * len(clear), [(x.category, x.top) for x in clear if not x.hit(5)]
    for cat in CLEAREST:
        assert any(x.category == cat for x in hits), f"no {cat} named in the top 5"


def test_every_object_is_framed(sightings):
    """Every object of the tiny set is seen from some viewpoint, and the summary scores only ImageNet classes."""
    unseen = [(x.scene, x.object, x.category) for x in sightings if x.image is None]
    assert unseen == []
    assert all(x.image.shape == (224, 224, 3) and 0.02 <= x.cover <= 1 for x in sightings)
    s = summarise(sightings)
    assert set(s["scored_categories"]) <= set(IMAGENET_EQUIVALENTS)
    assert "picture" not in s["scored_categories"] and "nightstand" not in s["scored_categories"]
