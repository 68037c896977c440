"""Studies: grids of trials (grid), their folders and runs (study), their statistics (summary)."""
