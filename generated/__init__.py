"""Generated code. Placeholder until make generate runs."""
