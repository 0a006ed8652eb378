"""CasADi code generation from the SymPy derivation."""
