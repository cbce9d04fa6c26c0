"""formFlowFoam's Python side: OpenFOAM cases and files (foamcase), the
neutral sheet file (sheetio, sheetResults), tutorial geometry
(hatGeometry, mouldGeometry), closed forms and references (stefanTheory,
membraneReference, thermoformingTheory) and the studies and benchmarks of
scripts/speedAccuracy and scripts/benchmark.

Installed editable into the project's virtual environment (.venv/) by
scripts/bootstrap; the command-line tools live in scripts/."""
