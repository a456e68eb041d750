"""``sumodrive study``: a grid of cells (method x hours x training weathers x λ x seed x recipe), each
collect → train → evaluate in a folder of its own, resumable step by step and cell by cell, and one
table and the figures of the whole grid (``docs/architecture.md``, layer 7).

* ``spec``: the spec file's schema, its checks, the cells it resolves to and their identities;
* ``cell``: one cell's folder, steps and markers;
* ``table``: ``study.csv``; ``figures``: its figures;
* ``run``: the study (the shared expert collection, the cells on processes or Ray, the outputs).
"""

from sumodrive.harness.study.run import StudyReport, plan_study, run_study
from sumodrive.harness.study.spec import Cell, Study, load_spec

__all__ = ["Cell", "Study", "StudyReport", "load_spec", "plan_study", "run_study"]
