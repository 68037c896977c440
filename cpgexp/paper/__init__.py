"""A paper's reproduction: its claims judged on tables (claims, claim_stats), the runs that
make the tables and the report (reproduce), and the figures drawn from its claims."""
