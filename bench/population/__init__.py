"""Populations of vehicles and scenarios: members, their runs in one batch, member-level statistics.

See ``docs/populations.md``.  :func:`load_population` reads ``conf/population/<name>.yaml``;
:func:`run_population` simulates its members with built parts; :func:`member_means`
aggregates seeds within a member.
"""

from bench.population.members import Member, Population, load_population, population_names
from bench.population.run import MEMBER_PREFIX, compile_helpers, member_columns, run_population
from bench.population.stats import MEMBER_KEYS, member_means

__all__ = ["MEMBER_KEYS", "MEMBER_PREFIX", "Member", "Population", "compile_helpers", "load_population",
           "member_columns", "member_means", "population_names", "run_population"]
