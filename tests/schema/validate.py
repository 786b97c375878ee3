#!/usr/bin/env python3
"""The schema's side of tests/schema: the JSON Schemas in assets/schema/ are valid draft 2020-12,
every lesson, scene and deck shipped in assets/ validates, every file in good/ validates, every
file in bad/ is refused (by the schema, or by a strict JSON reader: duplicate keys, NaN, numbers
past double range), and every file in loader_only/ validates: those break rules a schema cannot
state, which only the loader checks. The loader's side of the same folders is the GoogleTest
SchemaAgreement.* (tests/core/schema_agreement_test.cpp).

A case is a file NAME.json whose name starts with scene_ or deck_ (the schema it is for); bad/
and loader_only/ cases have NAME.error beside them with the loader's message. Adding a case is
adding the files: nothing here lists them.

Usage: validate.py SCHEMA_DIR ASSETS_DIR CASES_DIR
"""
import json
import math
import pathlib
import sys

try:
    import jsonschema
    from jsonschema import Draft202012Validator
except ImportError:
    print("python3-jsonschema is missing: run .ci/deps.sh (apt-get install python3-jsonschema)")
    sys.exit(1)

SCHEMA_OF_FORMAT = {"slerpviz-scene": "scene.schema.json", "slerpviz-deck": "deck.schema.json"}


class NotJson(Exception):
    pass


def strict_pairs(pairs):
    obj = {}
    for k, v in pairs:
        if k in obj:
            raise NotJson(f"duplicate key {k!r}")
        obj[k] = v
    return obj


def strict_float(text):
    v = float(text)
    if not math.isfinite(v):
        raise NotJson(f"number out of double range: {text}")
    return v


def no_constant(name):
    raise NotJson(f"{name} is not JSON")


def load_strict(path):
    """The document as the loader's JSON reader sees it; NotJson where that reader refuses it."""
    try:
        return json.loads(path.read_text(encoding="utf-8"), object_pairs_hook=strict_pairs,
                          parse_float=strict_float, parse_constant=no_constant)
    except json.JSONDecodeError as e:
        raise NotJson(f"invalid JSON: {e}") from e


def make_validators(schema_dir):
    schemas = {}
    for name in SCHEMA_OF_FORMAT.values():
        schemas[name] = json.loads((schema_dir / name).read_text(encoding="utf-8"))
        Draft202012Validator.check_schema(schemas[name])
    # The deck schema refers to the scene schema by its file name ("scene.schema.json#/$defs/play").
    try:  # jsonschema >= 4.18
        from referencing import Registry
        from referencing.jsonschema import DRAFT202012
        registry = Registry().with_resources(
            (name, DRAFT202012.create_resource(doc)) for name, doc in schemas.items())
        return {n: Draft202012Validator(d, registry=registry) for n, d in schemas.items()}
    except ImportError:  # Debian 12's 4.10: the files' own URIs as base, so the name resolves
        uri = {n: (schema_dir / n).resolve().as_uri() for n in schemas}
        store = {uri[n]: d for n, d in schemas.items()}
        return {n: Draft202012Validator(d, resolver=jsonschema.RefResolver(uri[n], d, store=store))
                for n, d in schemas.items()}


def schema_errors(validators, name, path):
    """The schema's (or the strict JSON reader's) reasons to refuse the file; [] if it validates."""
    try:
        doc = load_strict(path)
    except NotJson as e:
        return [str(e)]
    errors = sorted(validators[name].iter_errors(doc), key=lambda e: list(e.absolute_path))
    return [f"{'/'.join(map(str, e.absolute_path)) or '(document)'}: {e.message}" for e in errors]


def case_schema(path):
    for prefix, name in (("scene_", "scene.schema.json"), ("deck_", "deck.schema.json")):
        if path.name.startswith(prefix):
            return name
    return None


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 64
    schema_dir, assets_dir, cases_dir = (pathlib.Path(a) for a in sys.argv[1:])
    validators = make_validators(schema_dir)
    failures = []
    counts = {}

    def expect(path, name, valid, why):
        errors = schema_errors(validators, name, path)
        counts[why] = counts.get(why, 0) + 1
        if valid and errors:
            failures.append(f"{path}: {why}, but the schema refuses it: {errors[0]}")
        if not valid and not errors:
            failures.append(f"{path}: {why}, but the schema accepts it")

    for path in sorted(assets_dir.rglob("*.json")):
        if schema_dir.resolve() in path.resolve().parents:
            continue
        try:
            fmt = load_strict(path).get("format")
        except (NotJson, AttributeError):
            fmt = None
        if fmt not in SCHEMA_OF_FORMAT:
            failures.append(f"{path}: shipped JSON of no known format ({fmt!r})")
            continue
        expect(path, SCHEMA_OF_FORMAT[fmt], True, "shipped in assets/")

    for folder, valid, why in (("good", True, "a good case"), ("bad", False, "a bad case"),
                               ("loader_only", True, "a rule only the loader checks")):
        files = sorted((cases_dir / folder).glob("*.json"))
        if not files:
            failures.append(f"{cases_dir / folder}: no cases")
        for path in files:
            name = case_schema(path)
            if name is None:
                failures.append(f"{path}: the name must start with scene_ or deck_")
                continue
            if not valid or folder == "loader_only":
                if not path.with_suffix(".error").is_file():
                    failures.append(f"{path}: no {path.with_suffix('.error').name} beside it")
            expect(path, name, valid, why)

    for why, n in counts.items():
        print(f"{n:4d} {why}")
    for f in failures:
        print("FAIL", f)
    try:
        from importlib.metadata import version
        jsonschema_version = version("jsonschema")
    except Exception:  # an installation without its metadata
        jsonschema_version = "?"
    print(f"jsonschema {jsonschema_version}: "
          f"{sum(counts.values())} files, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
