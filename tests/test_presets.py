"""What each preset is: its scene set, its episode version, its training recipe, and the folders they key."""

from vlncl.agent.pipeline import preset_train_config, split_overrides
from vlncl.config import data_path, get_preset
from vlncl.data.episodes import EpisodeConfig
from vlncl.scenes.sets import get_set


def test_default_is_generator_4_with_episode_version_5():
    assert get_set("default") is get_set("default-v5") and get_set("default").generator == 4
    for preset in ("default", "paper"):
        assert get_preset(preset).episode_version == EpisodeConfig.for_preset(preset).version == 5
        assert data_path("W", "default-v5-seed0", preset, 0).name == f"default-v5-seed0-{preset}-seed0-e5"
    # tiny keeps the committed tiny-v2 set and version 1 (the golden files pin it), in the unversioned folder
    assert get_set("tiny").version == "tiny-v2"
    assert EpisodeConfig.for_preset("tiny").version == 1 and data_path("W", "tiny", "tiny", 3).name == "tiny-tiny-seed3"
    # an explicit version still names its own folder
    assert data_path("W", "default-v5-seed0", "default", 0, version=2).name.endswith("-e2")


def test_the_previous_default_keeps_the_name_its_folders_record():
    # default-v3's scene_set.json files say "default": the set keeps that name, so their identity (a hash of the
    # file) and the runs made on them still match
    v3 = get_set("default-v3")
    assert (v3.name, v3.version, v3.generator) == ("default", "default-v3", 2)
    assert get_set("default-v5").name == "default-v5"


def test_the_default_recipe_and_its_overrides():
    t = preset_train_config("default")
    assert (t.iterations, t.word_dropout, t.weights.attr) == (1800, 0.1, 1.0)
    assert (t.weights.il, t.weights.rl) == (1.0, 0.5)  # the weights it does not name keep LossWeights' defaults
    tiny = preset_train_config("tiny")
    assert (tiny.word_dropout, tiny.weights.attr) == (0.0, 0.0)
    _, t_set, w_set = split_overrides({"weights.attr": 0.0, "train.word_dropout": 0.0})
    off = preset_train_config("default", t_set, w_set, seed=4, blind=True, iterations=50)
    assert (off.iterations, off.word_dropout, off.weights.attr, off.seed, off.blind) == (50, 0.0, 0.0, 4, True)
