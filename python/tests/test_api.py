"""The public API of the package: every name ``import runsafe; runsafe.X`` offers, the public
members of its classes and the parameters of its functions. The package is split into modules
(records, spectra, assessment, jobs); this fails if a name, a member or a parameter disappears
from ``runsafe`` — a change of the API must change this list on purpose."""
import inspect

import runsafe

# The names of runsafe.__all__ (and PathLike, used in the documented signatures).
PUBLIC = [
    "BatchResult", "DeriveJob", "DeriveResult", "Engine", "Error", "InputError", "PathLike", "Record",
    "Result", "SiValue", "Spectrum", "__version__", "batch", "batch_block", "batch_row_count", "bundle",
    "check", "compare", "data_root", "derive", "derive_spec", "editions", "ground_classes", "period_grid",
    "read_record", "record_formats", "si", "spectrum",
]

MEMBERS = {
    "Record": ["dt", "duration", "metadata", "pga", "samples", "samples_in", "samples_sha256", "t0", "units"],
    "Result": ["bundle", "combination", "data_status", "edition", "exit_code", "governing_motion", "index",
               "indicative", "indicative_reasons", "limit", "margin", "message", "motions", "passed",
               "response", "status", "to_json", "trace", "unit", "utilisation", "vehicle", "verdict", "warnings",
               "edition_title"],
    "Engine": ["assess", "batch_block", "bundle", "compare", "default_edition", "editions", "ground_classes"],
    "BatchResult": ["records"],
    "DeriveJob": ["command_line", "identity", "labels", "merge", "motions", "run_unit", "skipped",
                  "teq_count", "units"],
    "DeriveResult": ["csv", "edition", "report", "svg", "write"],
    "Spectrum": ["periods", "sd", "sv", "psv", "psa", "sa", "damping"],
    "SiValue": ["value", "unit", "value_si", "name", "definition"],
}

PARAMETERS = {
    "Record": ["samples", "dt", "units", "source", "_motion"],
    "Engine": ["provisions_dir", "ground_dir", "plugin_dirs", "plugins"],
    "read_record": ["path", "units", "dt", "format", "component", "column", "time_column", "decimal"],
    "record_formats": [],
    "data_root": [],
    "bundle": ["result", "kwargs"],
    "spectrum": ["samples", "dt", "units", "periods", "damping"],
    "si": ["samples", "dt", "units", "definition", "edition", "provisions_dir"],
    "period_grid": ["t1", "t2", "step"],
    "check": ["teq", "ground", "level", "edition", "motion", "kwargs"],
    "editions": [],
    "ground_classes": [],
    "batch": ["csv", "rows", "allow_motion_outside", "engine"],
    "batch_block": ["csv", "begin", "end", "allow_motion_outside", "engine"],
    "batch_row_count": ["csv"],
    "derive": ["motion_set", "vehicle", "teq_block", "options"],
    "derive_spec": ["motion_set", "vehicle", "options"],
    "DeriveJob": ["spec"],
    "Engine.assess": ["self", "teq", "ground", "level", "edition", "motion", "motion_units", "motion_dt",
                      "motion_format", "strict"],
    "Engine.bundle": ["self", "result", "motion", "motion_units", "motion_dt", "motion_format", "sign_key"],
    "Engine.batch_block": ["self", "csv", "begin", "end", "allow_motion_outside"],
    "Engine.editions": ["self"],
    "Engine.ground_classes": ["self"],
    "Record.samples_in": ["self", "units"],
    "Result.bundle": ["self", "kwargs"],
    "Result.to_json": ["self"],
    "BatchResult.records": ["self"],
    "DeriveJob.units": ["self", "teq_block"],
    "DeriveJob.run_unit": ["self", "unit"],
    "DeriveJob.merge": ["self", "parts"],
    "DeriveResult.write": ["self", "directory"],
}


def test_every_public_name_is_there():
    missing = [n for n in PUBLIC if not hasattr(runsafe, n)]
    assert not missing, f"runsafe lost public names: {missing}"
    assert sorted(set(PUBLIC) - {"PathLike"}) == sorted(runsafe.__all__)


def test_every_public_member_is_there():
    for cls, members in MEMBERS.items():
        c = getattr(runsafe, cls)
        fields = getattr(c, "__dataclass_fields__", {})  # a dataclass's fields without a default
        lost = [m for m in members if not (hasattr(c, m) or m in fields)]
        assert not lost, f"runsafe.{cls} lost {lost}"


def test_parameters_unchanged():
    for name, params in PARAMETERS.items():
        obj = runsafe
        for part in name.split("."):
            obj = getattr(obj, part)
        assert list(inspect.signature(obj).parameters) == params, name


def test_errors_are_the_kernels():
    # One Error type, whichever module raises it: `except runsafe.Error` catches every one.
    assert issubclass(runsafe.InputError, runsafe.Error)
    assert runsafe.Error is runsafe._runsafe.Error
