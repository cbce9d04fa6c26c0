"""formFlowFoam's Python side: OpenFOAM cases and files (foamcase: fields,
mesh lists and dictionaries through foamlib, ascii or binary), the
neutral sheet file (sheetio: read_sheet, write_sheet, sheet_path), the
sheet results of foamToVTK (sheetResults), tutorial geometry
(hatGeometry, mouldGeometry), closed forms and references (stefanTheory,
membraneReference, thermoformingTheory) and the studies and benchmarks of
scripts/speedAccuracy and scripts/benchmark.

Installed editable into the project's virtual environment (.venv/) by
scripts/bootstrap; the command-line tools live in scripts/."""
