"""The Python side's defaults are config/localizer.yaml's, read through
edenet_localization.defaults: every preprocessing and window key, and the default weights
(a package:// URL, resolved as the C++ side resolves it)."""
import os

import yaml

from edenet_localization import defaults

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def shipped():
    with open(os.path.join(ROOT, "config", "localizer.yaml")) as f:
        return yaml.safe_load(f)


def test_the_package_root_is_this_checkout():
    assert os.path.samefile(defaults.package_root(), ROOT)
    assert os.path.samefile(defaults.localizer_config(), os.path.join(ROOT, "config", "localizer.yaml"))


def test_preprocessing_and_window_defaults_are_the_yamls():
    yml = shipped()
    pre = defaults.preprocess_defaults()
    assert set(pre) == set(defaults.PREPROCESS_KEYS)
    for key in defaults.PREPROCESS_KEYS:
        assert pre[key] == yml[key], key
    assert defaults.preprocess_defaults(depth_bins=32)["depth_bins"] == 32
    window = defaults.window_defaults()
    assert window == {k: yml[k] for k in defaults.WINDOW_KEYS}
    assert window["window_spacing_m"] == 0.05 and window["window_length"] == 100


def test_default_weights_resolve_against_the_package_root(tmp_path):
    yml = shipped()
    assert yml["weights"] == "package://edenet_localization/config/weights/edenet_grounded_v2.edenet"
    assert defaults.default_weights() == os.path.join(defaults.package_root(), "config", "weights",
                                                      "edenet_grounded_v2.edenet")
    assert os.path.isfile(defaults.default_weights())
    own = tmp_path / "own.yaml"
    own.write_text("weights: /data/w.edenet\nremove_dc: false\n")
    assert defaults.default_weights(str(own)) == "/data/w.edenet"
    assert defaults.localizer_defaults(str(own))["remove_dc"] is False
