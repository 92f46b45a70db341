#!/usr/bin/env python3
"""Validates JSON documents against a JSON Schema (draft 2020-12), stdlib only.

It implements the subset docs/report-schema.json uses: type (a name or a list), const,
enum, minimum, pattern, properties, required, additionalProperties (a boolean or a schema), items
(one schema), anyOf, $ref to "#/$defs/NAME", and the annotations $schema, $id, title,
description. Any other keyword in the schema is an error here, so that the schema cannot
grow past what is checked. When the `jsonschema` package is importable (Debian's
python3-jsonschema), each document is validated by it too.

Usage: json_schema_subset.py SCHEMA.json DOC.json...; exit 0 when every document is valid,
1 with one line per error otherwise.
"""
import json
import re
import sys

ANNOTATIONS = {"$schema", "$id", "title", "description", "$defs"}
KEYWORDS = {"type", "const", "enum", "minimum", "pattern", "properties", "required",
            "additionalProperties", "items", "anyOf", "$ref"} | ANNOTATIONS

TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "null": lambda v: v is None,
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
}


def check_schema(schema, where="#"):
    if not isinstance(schema, dict):
        raise ValueError(f"{where}: a schema is an object")
    unknown = set(schema) - KEYWORDS
    if unknown:
        raise ValueError(f"{where}: keywords outside the checked subset: {sorted(unknown)}")
    for name, sub in schema.get("$defs", {}).items():
        check_schema(sub, f"{where}/$defs/{name}")
    for name, sub in schema.get("properties", {}).items():
        check_schema(sub, f"{where}/properties/{name}")
    if "items" in schema:
        check_schema(schema["items"], f"{where}/items")
    for i, sub in enumerate(schema.get("anyOf", [])):
        check_schema(sub, f"{where}/anyOf/{i}")
    extra = schema.get("additionalProperties", True)
    if not isinstance(extra, bool):
        check_schema(extra, f"{where}/additionalProperties")


def validate(value, schema, root, path, errors):
    if "$ref" in schema:
        ref = schema["$ref"]
        if not ref.startswith("#/$defs/"):
            errors.append(f"{path}: unsupported $ref {ref}")
            return
        validate(value, root["$defs"][ref[len("#/$defs/"):]], root, path, errors)
    if "anyOf" in schema:
        for sub in schema["anyOf"]:
            trial = []
            validate(value, sub, root, path, trial)
            if not trial:
                break
        else:
            errors.append(f"{path}: matches none of anyOf")
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(TYPES[t](value) for t in types):
            errors.append(f"{path}: {json.dumps(value)[:60]} is not {' or '.join(types)}")
            return
    if "const" in schema and value != schema["const"]:
        errors.append(f"{path}: {json.dumps(value)[:60]} is not {json.dumps(schema['const'])}")
    if "enum" in schema and value not in schema["enum"]:
        errors.append(f"{path}: {json.dumps(value)[:60]} is not one of {schema['enum']}")
    if "minimum" in schema and TYPES["number"](value) and value < schema["minimum"]:
        errors.append(f"{path}: {value} is below {schema['minimum']}")
    if "pattern" in schema and isinstance(value, str) and not re.search(schema["pattern"], value):
        errors.append(f"{path}: {value!r} does not match {schema['pattern']}")
    if isinstance(value, dict):
        props = schema.get("properties", {})
        for key in schema.get("required", []):
            if key not in value:
                errors.append(f"{path}: missing \"{key}\"")
        for key, v in value.items():
            extra = schema.get("additionalProperties", True)
            if key in props:
                validate(v, props[key], root, f"{path}.{key}", errors)
            elif extra is False:
                errors.append(f"{path}: \"{key}\" is not in the schema")
            elif isinstance(extra, dict):
                validate(v, extra, root, f"{path}.{key}", errors)
    if isinstance(value, list) and "items" in schema:
        for i, v in enumerate(value):
            validate(v, schema["items"], root, f"{path}[{i}]", errors)


def main(schema_path, docs):
    with open(schema_path) as f:
        schema = json.load(f)
    check_schema(schema)
    try:
        import jsonschema  # optional: the full validator, when installed
    except ImportError:
        jsonschema = None
    bad = 0
    for doc in docs:
        with open(doc) as f:
            value = json.load(f)
        errors = []
        validate(value, schema, schema, "report", errors)
        if jsonschema is not None:
            validator = jsonschema.Draft202012Validator(schema)
            errors += [f"(jsonschema) {e.json_path}: {e.message}" for e in validator.iter_errors(value)]
        for e in errors[:20]:
            print(f"{doc}: {e}")
        bad += bool(errors)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
