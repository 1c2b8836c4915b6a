"""Example problems served as optbench plugins (``python -m`` each module)."""
