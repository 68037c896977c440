"""Physics engines behind the one quadruped world contract; the only modules that import them."""
