"""The section table: the report's sections in page order. Each entry names the section's id
(its HTML anchor), its title and the function that builds it, build(ctx, sec) (core.Section).
Add a section by writing a module with a build function and listing it here."""
from collections import namedtuple

from . import accuracy_cost, benchmark_suite, benchmarks, collapse, column, convergence, exact_fos, fos, records, stability, time_to_fos, validation

SectionSpec = namedtuple("SectionSpec", "id title build")

SECTIONS = (
    SectionSpec("column", "Gravity column", column.build),
    SectionSpec("collapse", "Collapse of the cracked slopes", collapse.build),
    SectionSpec("validation", "Validation against laboratory collapses", validation.build),
    SectionSpec("stability", "Stability", stability.build),
    SectionSpec("fos", "Factor of safety", fos.build),
    SectionSpec("convergence", "Convergence of the factor of safety", convergence.build),
    SectionSpec("exact_fos", "Exact factors of safety", exact_fos.build),
    SectionSpec("benchmark_suite", "Benchmark suite", benchmark_suite.build),
    SectionSpec("accuracy_cost", "Accuracy against cost", accuracy_cost.build),
    SectionSpec("time_to_fos", "Time to a factor of safety", time_to_fos.build),
    SectionSpec("records", "Verification records", records.build),
    SectionSpec("benchmarks", "Benchmarks", benchmarks.build),
)
