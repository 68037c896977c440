"""The claims themselves tested: on synthetic tables with the papers' effects every claim is
reproduced (a claim that cannot pass measures nothing either), and on tables where its
content is destroyed it comes out reproduced in at most 5 % of draws.

Two nulls, each fixed before looking at a verdict:
- relational claims (compare, extreme, correlation, and the rates of a parameter sweep):
  the labels they compare are permuted — mechanism and situation jointly, the swept value,
  the learner's before/after phase, a seed's episode numbers;
- absolute claims (a value against a bound, a rate against its null rate): label shuffles
  keep an absolute statement true wherever it holds in every cell, so each claim's own
  measurements are redrawn at its null instead: values reflected about the bound with
  random signs (the one-sample analogue of a permutation), events drawn at `null_rate`.
Each draw judges the whole claims file, Benjamini-Hochberg included, as a report does.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest

import paper_tables
from cpgexp.paper.claims import Claim, judge_all, load_claims, select
from cpgexp.resources import conf_dir

DRAWS = {"pm_pr": 10, "looper": 20, "biped": 20}  # per null (pm-pr: 1 s a draw)
MAX_SHARE = 0.05    # a claim may come out reproduced in at most 5 % of the draws
MAKERS = {"pm_pr": paper_tables.pm_pr, "looper": paper_tables.looper, "biped": paper_tables.biped}
SWEPT = {"fig4": ["feedback.gain"], "fig5": ["feedback.threshold"],
         "situations": ["feedback", "scenario"], "evaluation": ["phase"]}


def absolute(claim: Claim, tables: dict[str, pd.DataFrame]) -> bool:
    """A claim about one cell's level rather than a difference between labels."""
    return claim.test == "value" or (claim.test == "rate" and claim.table not in ("fig4", "fig5"))


def permuted(claims: list[Claim], tables: dict[str, pd.DataFrame],
             rng: np.random.Generator) -> dict[str, pd.DataFrame]:
    """Every table with its labels shuffled across rows (a learning curve: its episode
    numbers within each seed; a correlation: its second column, breaking the pairs)."""
    out = {}
    pairs = {(c.table, c.other) for c in claims if c.test == "correlation"}
    for name, table in tables.items():
        table = table.copy()
        for _, other in (p for p in pairs if p[0] == name):
            table[other] = rng.permutation(table[other].to_numpy())
        if name == "curve":
            table["episode"] = table.groupby("run")["episode"].transform(
                lambda e: rng.permutation(e.to_numpy()))
        for_labels = SWEPT.get(name)
        if for_labels:
            order = rng.permutation(len(table))
            table[for_labels] = table[for_labels].to_numpy()[order]
        out[name] = table
    return out


def at_null(claims: list[Claim], tables: dict[str, pd.DataFrame],
            rng: np.random.Generator) -> dict[str, pd.DataFrame]:
    """Each absolute claim's cell redrawn at its null: values reflected about the bound with
    random signs, or events drawn at null_rate."""
    out = {name: table.copy() for name, table in tables.items()}
    for claim in claims:
        table = out[claim.table]
        rows = select(table, claim.select).index
        if claim.test == "value":
            bound = claim.low if claim.low is not None else claim.high
            values = pd.to_numeric(table.loc[rows, claim.metric], errors="coerce")
            signs = rng.choice([-1.0, 1.0], len(rows))
            table.loc[rows, claim.metric] = bound + signs * (values - bound)
        else:
            table.loc[rows, claim.column] = rng.random(len(rows)) < claim.null_rate
    return out


@pytest.mark.parametrize("paper", list(MAKERS))
def test_every_claim_is_reproduced_on_tables_with_the_papers_effects(paper):
    claims = load_claims(conf_dir() / "paper" / f"{paper}.yaml")
    results = judge_all(claims, MAKERS[paper](np.random.default_rng(1)), resamples=0)
    in_conflict = {c.id for c in claims.claims if c.conflicts} | {
        other for c in claims.claims for other in c.conflicts}
    failed = [(r.claim.id, r.verdict, r.reason) for r in results
              if r.verdict != "reproduced" and r.claim.id not in in_conflict
              and r.claim.untestable is None]
    assert not failed
    # of each pair the paper states that cannot both hold, the tables honour one side
    assert all(r.verdict in ("reproduced", "contradicted") for r in results
               if r.claim.id in in_conflict)


@pytest.mark.parametrize("paper", list(MAKERS))
def test_no_claim_passes_on_tables_whose_content_is_destroyed(paper):
    claims = load_claims(conf_dir() / "paper" / f"{paper}.yaml")
    rng = np.random.default_rng(2)
    tables = MAKERS[paper](rng)
    judged = [c for c in claims.claims if c.untestable is None]
    hits = {c.id: 0 for c in judged}
    families = {kind: [c for c in judged if absolute(c, tables) == kind] for kind in (False, True)}
    for _ in range(DRAWS[paper]):
        for kind, null in ((False, permuted(families[False], tables, rng)),
                           (True, at_null(families[True], tables, rng))):
            claims.claims = families[kind]  # each null judged as its own family
            for result in judge_all(claims, null, resamples=0):
                hits[result.claim.id] += result.verdict == "reproduced"
    share = {cid: k / DRAWS[paper] for cid, k in hits.items()}
    assert {cid: s for cid, s in share.items() if s > MAX_SHARE} == {}


def test_the_null_catches_a_test_that_cannot_fail(monkeypatch):
    """The harness is not blind: a compare test whose p is always 0 is reproduced on every
    permuted table."""
    import cpgexp.paper.claim_stats as claim_stats

    real = claim_stats.compare
    monkeypatch.setattr(claim_stats, "compare",
                        lambda *args: dataclasses.replace(real(*args), p=0.0, p_opposite=1.0))
    claims = load_claims(conf_dir() / "paper" / "pm_pr.yaml")
    claims.claims = [c for c in claims.claims if c.id == "f7_pr_faster_S1"]
    rng = np.random.default_rng(3)
    tables = paper_tables.pm_pr(rng)
    assert all(judge_all(claims, permuted([], tables, rng), resamples=0)[0].verdict == "reproduced"
               for _ in range(3))
