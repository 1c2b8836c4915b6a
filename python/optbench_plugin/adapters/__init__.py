"""Adapters: library optimisers served as optbench plugins (``python -m`` each module)."""
