"""The Python side's defaults, read from config/localizer.yaml: the one source of the
preprocessing and window settings and of the default weights, which the C++ localizer, the
launch files and the offline tools read too. Nothing here repeats a value of that file."""
import functools
import os

import yaml

try:
    import rospkg
except ImportError:  # no ROS: only a source checkout can be found
    rospkg = None

# The preprocessing keys of config/localizer.yaml (PreprocessConfig). A weights file must
# carry all of them, so a model never runs behind preprocessing it was not trained with.
PREPROCESS_KEYS = ("remove_dc", "dewow_window_ns", "time_zero_mode", "time_zero_ns",
                   "first_break_threshold", "first_break_offset_ns", "crop_start_ns",
                   "crop_end_ns", "depth_bins", "gain_linear_per_ns", "gain_exp_db_per_ns",
                   "gain_max", "agc_window_ns", "agc_max_gain", "background_window",
                   "normalization")
# The rolling window's keys (ScanPipelineConfig).
WINDOW_KEYS = ("window_length", "window_spacing_m", "window_sweep_stride", "window_max_gap_s",
               "window_max_distance_jump_m")


@functools.lru_cache(maxsize=1)
def package_root():
    """The package's folder: where ROS finds it (the source checkout in a devel space, the
    share folder once installed), else the checkout this module lies in."""
    if rospkg is not None:
        try:
            return rospkg.RosPack().get_path("edenet_localization")
        except rospkg.ResourceNotFound:  # outside a ROS environment
            pass
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def localizer_config():
    """Path of the shipped config/localizer.yaml."""
    return os.path.join(package_root(), "config", "localizer.yaml")


def resolve_package_url(url):
    """`package://<package>/<path>` (the ROS resource convention the C++ side resolves
    too) as a file path; any other text unchanged."""
    scheme = "package://"
    if not url or not url.startswith(scheme):
        return url
    package, _, rest = url[len(scheme):].partition("/")
    if package == "edenet_localization":
        root = package_root()
    elif rospkg is not None:
        root = rospkg.RosPack().get_path(package)
    else:
        raise ValueError(f"{url}: no ROS environment to find package {package!r} in")
    return os.path.join(root, rest) if rest else root


def localizer_defaults(config=None):
    """Every key of config/localizer.yaml (or of `config`), with `weights` and `map`
    resolved to file paths."""
    with open(config or localizer_config()) as f:
        values = yaml.safe_load(f)
    for key in ("weights", "map"):
        values[key] = resolve_package_url(values.get(key))
    return values


def preprocess_defaults(depth_bins=None, config=None):
    """The preprocessing keys of the shipped configuration, depth_bins optionally replaced
    (a model of another input height, in tests and examples)."""
    values = localizer_defaults(config)
    pre = {k: values[k] for k in PREPROCESS_KEYS}
    if depth_bins is not None:
        pre["depth_bins"] = depth_bins
    return pre


def window_defaults(config=None):
    values = localizer_defaults(config)
    return {k: values[k] for k in WINDOW_KEYS}


def default_weights(config=None):
    """The weights file the localizer runs unless told otherwise (absolute path)."""
    return localizer_defaults(config)["weights"]
