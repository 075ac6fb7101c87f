"""The SPH / FEM / LEM comparison report, one module per section (see sections.py).

reports/make_report.py is the entry point; build.py drives the section table in sections.py
and fills template.html. Numbers in the prose come from the results (results.py reads them)
or, for published reference values, from published.py.
"""
