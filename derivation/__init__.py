"""SymPy derivation of the averaged model and the backstepping law (build time only)."""
