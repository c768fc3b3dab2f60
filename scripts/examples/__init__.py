"""The bundled examples, built from code: scripts/make_examples.py runs them."""
