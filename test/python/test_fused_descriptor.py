"""EDENet and DEC fused (evaluation.methods.fused): the fused rows are unit vectors whose dot
product is (1 - w) times the first method's similarity plus w times DEC's, so one
nearest-neighbour search ranks by the weighted sum; names FIRST*dec[W] parse to the first
method and the weight, and a weight outside (0, 1) is refused by name."""
import numpy as np
import pytest

from edenet_localization.evaluation.methods import make, retrieve
from edenet_localization.evaluation.methods.dec import dec_descriptor
from edenet_localization.evaluation.methods.fused import Fused, fusion
from fixtures import Windows


class Table:
    """A first method with fixed (not unit-norm) feature rows, by window index."""
    name = "table"

    def __init__(self, rows):
        self.rows = np.asarray(rows, np.float32)

    def features(self, ws, idx):
        return self.rows[np.asarray(idx)]


def test_the_fused_similarity_is_the_weighted_sum_of_both():
    rng = np.random.default_rng(4)
    ws = Windows(rng.normal(size=(6, 2, 16, 20)))
    rows = rng.normal(size=(6, 5)) * 3.0
    unit = rows / np.linalg.norm(rows, axis=1, keepdims=True)
    dec = dec_descriptor(ws.windows)
    for w in (0.2, 0.8):
        f = Fused(Table(rows), w).features(ws, np.arange(6))
        assert f.shape == (6, 5 + dec.shape[1])
        np.testing.assert_allclose(np.linalg.norm(f, axis=1), 1.0, atol=1e-5)
        np.testing.assert_allclose(f @ f.T, (1 - w) * unit @ unit.T + w * dec @ dec.T, atol=1e-5)


def test_the_weight_decides_which_similarity_ranks():
    # Map window 1 is the first method's best for query 0, map window 2 DEC's: a small DEC
    # weight keeps the first method's answer, a large one takes DEC's.
    rng = np.random.default_rng(8)
    q = rng.normal(size=(1, 16, 20))
    ws = Windows([q, rng.normal(size=(1, 16, 20)), q * 1.01 + 0.01 * rng.normal(size=(1, 16, 20))])
    rows = np.array([[1.0, 0.0], [0.99, 0.141], [-1.0, 0.0]])
    for w, best in ((0.1, 0), (0.9, 1)):
        m = Fused(Table(rows), w)
        top, _ = retrieve(m, ws, m.features(ws, [1, 2]), np.array([0]), k=2)
        assert top[0, 0] == best, (w, top)


def test_names_parse_to_the_first_method_and_the_weight():
    assert fusion("edenet*dec") == ("edenet", 0.5)
    assert fusion("edenet_real_v2_fused*dec0.8") == ("edenet_real_v2_fused", 0.8)
    assert fusion("edenet") is None and fusion("edenet+dec") is None and fusion("*dec0.5") is None
    with pytest.raises(ValueError, match="DEC weight 1.5 must be in"):
        fusion("edenet*dec1.5")
    assert make("ncc*dec0.3").weight == 0.3 and make("ncc*dec0.3").name == "ncc*dec0.3"
    with pytest.raises(ValueError, match="weights"):
        make("edenet*dec")  # the EDENet half still needs its weights


def test_evaluate_resolves_a_fused_label_to_its_weights():
    import argparse
    from edenet_localization.evaluation.harness import method_specs
    a = argparse.Namespace(weights=["mine=/tmp/w.edenet"], methods="ncc,mine,mine*dec0.4")
    assert method_specs(a)[1:] == [("mine", "edenet", "/tmp/w.edenet"),
                                   ("mine*dec0.4", "edenet*dec0.4", "/tmp/w.edenet")]
    with pytest.raises(SystemExit, match="other\\*dec0.4"):
        method_specs(argparse.Namespace(weights=[], methods="other*dec0.4"))


class ShiftedWindows(Windows):
    """A WindowSet stand-in with a depth-shifted view (at_shift): shift k rolls the windows
    k + 1 rows deeper."""

    def __init__(self, windows, shift=None):
        super().__init__(windows)
        self.shift = shift

    def at_shift(self, k):
        return ShiftedWindows(self.windows, k)

    def batch(self, idx):
        w = self.windows[np.asarray(idx)]
        return w if self.shift is None else np.roll(w, self.shift + 1, axis=2)


def test_a_depth_shifted_view_shifts_the_first_descriptor_and_keeps_dec_as_recorded():
    from edenet_localization.evaluation.methods.dec import DEC

    class FirstOfWindows:
        name = "flat"

        def features(self, ws, idx):
            return ws.batch(idx).reshape(len(idx), -1)

    rng = np.random.default_rng(6)
    ws = ShiftedWindows(rng.normal(size=(3, 1, 16, 20)))
    w = 0.4
    plain, shifted = (Fused(FirstOfWindows(), w).features(v, [0, 1, 2]) for v in (ws, ws.at_shift(0)))
    n = 16 * 20
    np.testing.assert_allclose(shifted[:, n:], plain[:, n:], atol=1e-6)  # DEC: the recorded windows
    np.testing.assert_allclose(shifted[:, n:] / np.sqrt(w), DEC().features(ws, [0, 1, 2]), atol=1e-5)
    assert not np.allclose(shifted[:, :n], plain[:, :n])                   # the first: the shifted ones
