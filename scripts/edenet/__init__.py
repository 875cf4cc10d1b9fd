"""EDENet reference model (PyTorch), its MAC count and its weights file (see docs/edenet.md)."""
