"""EDENet reference model (PyTorch), its MAC count, its weights file and its training data
and steps (see docs/edenet.md)."""
