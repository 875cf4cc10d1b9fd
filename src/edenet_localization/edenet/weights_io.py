"""EDENet weights file (format version 1; specification in docs/edenet.md).

  bytes 0..7   magic b"EDENETWT"
  8..11        u32 LE format version (1)
  12..15       u32 LE header length H
  16..16+H     UTF-8 JSON header: arch (EdenetConfig keys), input_shape [C, D', L],
               preprocess (config/localizer.yaml preprocessing keys; background_window,
               agc_window_ns and agc_max_gain may be absent in files written before they
               existed: they were trained without the step, which reads as off), tensors
               [{name, shape}]
  ...          the tensors' float32 LE data, concatenated in header order
  last 32      SHA-256 over every byte before it (the fingerprint)
"""
import hashlib
import json
import os
import struct
from typing import Dict, Tuple

import numpy as np
import torch

from edenet_localization.defaults import PREPROCESS_KEYS, preprocess_defaults
from .config import EdenetConfig
from .model import EDENet
from ..atomic import atomic_open

MAGIC = b"EDENETWT"
VERSION = 1
# Added after format version 1 files were first written; absent = the step did not exist.
LATER_KEYS = {"background_window": 0, "agc_window_ns": 0.0}


def _with_later_keys(pre: dict) -> dict:
    """`pre` with the steps it predates switched off (the AGC's cap, moot then, as shipped)."""
    out = {**LATER_KEYS, **pre}
    if "agc_max_gain" not in out:
        out["agc_max_gain"] = preprocess_defaults()["agc_max_gain"]
    return out


def _check_preprocess(pre: dict, cfg: EdenetConfig) -> dict:
    # An export's canonical text names the AGC only when it is on (old fingerprints hold).
    pre = _with_later_keys(pre)
    missing = [k for k in PREPROCESS_KEYS if k not in pre]
    extra = [k for k in pre if k not in PREPROCESS_KEYS]
    if missing or extra:
        raise ValueError(f"preprocess: missing keys {missing}, unknown keys {extra}")
    if int(pre["depth_bins"]) != cfg.depth_bins:
        raise ValueError(f"preprocess depth_bins = {pre['depth_bins']} but the model input has "
                         f"{cfg.depth_bins} depth bins")
    return {k: pre[k] for k in PREPROCESS_KEYS}


def typed_preprocess_value(key: str, text: str):
    """A preprocessing value as written in an export's canonical text or on a command line,
    typed as the weights file stores it."""
    if key not in PREPROCESS_KEYS:
        raise ValueError(f"{key}: not a preprocessing key (one of {', '.join(PREPROCESS_KEYS)})")
    if key == "remove_dc":
        if text not in ("0", "1", "true", "false"):
            raise ValueError(f"remove_dc={text}: expected 0, 1, true or false")
        return text in ("1", "true")
    if key in ("time_zero_mode", "normalization"):
        return text
    try:
        return int(text) if key in ("depth_bins", "background_window") else float(text)
    except ValueError:
        raise ValueError(f"{key}={text}: not a number") from None


def encode(model: EDENet, preprocess: dict, meta: dict = None) -> bytes:
    cfg = model.cfg
    tensors = model.export_tensors()
    header = {"format": "edenet-weights", "version": VERSION, "arch": cfg.to_dict(),
              "input_shape": [cfg.channels, cfg.depth_bins, cfg.length],
              "preprocess": _check_preprocess(preprocess, cfg),
              "tensors": [{"name": k, "shape": list(v.shape)} for k, v in tensors.items()],
              "meta": meta or {}}
    hbytes = json.dumps(header, sort_keys=True, allow_nan=False).encode("utf-8")
    parts = [MAGIC, struct.pack("<II", VERSION, len(hbytes)), hbytes]
    parts += [v.numpy().astype("<f4").tobytes() for v in tensors.values()]
    body = b"".join(parts)
    return body + hashlib.sha256(body).digest()


def write_weights(path: str, model: EDENet, preprocess: dict, meta: dict = None) -> str:
    """Writes atomically (temporary file beside the target, then rename); returns the
    fingerprint as hex."""
    data = encode(model, preprocess, meta)
    with atomic_open(path, "wb") as f:
        f.write(data)
    return data[-32:].hex()


def read_weights(path: str) -> Tuple[dict, Dict[str, torch.Tensor]]:
    """Returns (header, tensors); raises ValueError naming the file and the fault."""
    with open(path, "rb") as f:
        data = f.read()
    def fail(what):
        raise ValueError(f"{path}: {what}")
    if len(data) < 16 + 32:
        fail(f"truncated: {len(data)} bytes is shorter than the fixed part (48)")
    if data[:8] != MAGIC:
        fail("not an EDENet weights file (bad magic)")
    version, hlen = struct.unpack("<II", data[8:16])
    if version != VERSION:
        fail(f"format version {version}, this reader supports {VERSION}")
    if 16 + hlen + 32 > len(data):
        fail(f"truncated: header length {hlen} runs past the end of the file")
    # The fingerprint covers every byte before it: checked before the header is parsed, so
    # nothing of a corrupted file is read as if it were true.
    if hashlib.sha256(data[:-32]).digest() != data[-32:]:
        fail("fingerprint mismatch (corrupted or truncated)")
    try:
        header = json.loads(data[16:16 + hlen].decode("utf-8"))
    except ValueError as e:
        fail(f"header is not UTF-8 JSON ({e})")
    if isinstance(header.get("preprocess"), dict):
        header["preprocess"] = _with_later_keys(header["preprocess"])
    counts = [int(np.prod(t["shape"])) for t in header["tensors"]]
    expected = 16 + hlen + 4 * sum(counts) + 32
    if len(data) != expected:
        fail(f"size {len(data)} bytes, header implies {expected}")
    tensors, off = {}, 16 + hlen
    for t, n in zip(header["tensors"], counts):
        arr = np.frombuffer(data, dtype="<f4", count=n, offset=off).reshape(t["shape"])
        tensors[t["name"]] = torch.from_numpy(arr.astype(np.float32))
        off += 4 * n
    return header, tensors


def redeclare_input(src: str, dst: str, changes: Dict[str, str]) -> str:
    """Writes `src`'s tensors to `dst` declared for another input: its preprocessing with
    `changes` (key -> text; window_spacing_m is the meta's column spacing). The engine and the
    evaluation refuse windows whose preprocessing differs from the weights', so weights meant
    for another antenna's input (its depth crop, its background removal, chosen on that
    site's lines) must say so. depth_bins is the model's input height and cannot change. The
    meta records the source's fingerprint and the changes. Returns the new fingerprint."""
    model, header = load_model(src)
    pre, meta = dict(header["preprocess"]), dict(header.get("meta", {}))
    for key, text in changes.items():
        if key == "window_spacing_m":
            spacing = float(text)
            if not spacing > 0:
                raise ValueError(f"window_spacing_m={text}: must be > 0")
            meta["window_spacing_m"] = spacing
        elif key == "depth_bins":
            raise ValueError("depth_bins: the model's input height; a new input height needs new weights")
        else:
            pre[key] = typed_preprocess_value(key, text)
    with open(src, "rb") as f:
        source_fp = f.read()[-32:].hex()
    meta["input_redeclared"] = {"from": source_fp, "changes": dict(changes)}
    return write_weights(dst, model, pre, meta)


def load_model(path: str) -> Tuple[EDENet, dict]:
    header, tensors = read_weights(path)
    model = EDENet(EdenetConfig.from_dict(header["arch"]))
    model.import_tensors(tensors)
    return model, header
