#!/usr/bin/python3
"""Prints the table of config keys of docs/workflow.md from workflow/schemas/config.schema.yaml,
the one place each key is defined: key, type, allowed range, meaning (unit in brackets).
After a change to the schema: scripts/config_keys.py, and paste the output over the table
(tests/workflow/check_tables.py fails while they differ)."""

import os

import yaml

SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow", "schemas",
                      "config.schema.yaml")


def resolve(node, schema):
    """The node with its $ref's definition merged in (the node's own description wins)."""
    while "$ref" in node:
        target = schema
        for part in node["$ref"].lstrip("#/").split("/"):
            target = target[part]
        node = {**target, **{k: v for k, v in node.items() if k != "$ref"}}
    return node


def type_text(node, schema):
    if "enum" in node:
        return "one of " + ", ".join(f"`{v}`" for v in node["enum"])
    kinds = node.get("type", "")
    text = " or ".join(kinds) if isinstance(kinds, list) else kinds
    if text == "array":
        return "list of " + type_text(resolve(node.get("items", {}), schema), schema)
    return text


def range_text(node, schema):
    if node.get("type") == "array":
        items = range_text(resolve(node.get("items", {}), schema), schema)
        count = f"≥ {node['minItems']} items" if node.get("minItems") else ""
        return "; each ".join(part for part in (count, items) if part)
    low = ("(", node["exclusiveMinimum"]) if "exclusiveMinimum" in node else \
        ("[", node["minimum"]) if "minimum" in node else None
    high = (")", node["exclusiveMaximum"]) if "exclusiveMaximum" in node else \
        ("]", node["maximum"]) if "maximum" in node else None
    if low and high:
        return f"{low[0]}{low[1]}, {high[1]}{high[0]}"
    if low:
        return f"{'>' if low[0] == '(' else '≥'} {low[1]}"
    if high:
        return f"{'<' if high[0] == ')' else '≤'} {high[1]}"
    if "pattern" in node:
        return f"`{node['pattern']}`"
    return ""


def rows(node, schema, key=""):
    """(key, type, range, meaning) per key, depth first; a mapping of a tool's options (title
    `tool options`) is one row naming its options."""
    node = resolve(node, schema)
    properties = node.get("properties", {})
    values = node.get("additionalProperties")
    if node.get("title") == "tool options":
        yield key, "options", ", ".join(f"`{name}`" for name in properties), node["description"]
    elif node.get("type") == "object" and not properties and isinstance(values, dict) \
            and resolve(values, schema).get("type") != "object":
        values = resolve(values, schema)
        yield key, "mapping to " + type_text(values, schema), range_text(values, schema), \
            node.get("description", "")
    elif node.get("type") == "object":
        if key and node.get("description"):
            yield key, "mapping", "", node["description"]
        for name, child in properties.items():
            yield from rows(child, schema, f"{key}.{name}" if key else name)
        if isinstance(values, dict):
            placeholder = "<knob>" if "propertyNames" in node else "<name>"
            yield from rows(values, schema, f"{key}.{placeholder}")
    else:
        yield key, type_text(node, schema), range_text(node, schema), node.get("description", "")


def cell(text):
    """Markdown table cell: `|` would end the cell, `<` open an HTML tag."""
    return text.replace("|", "\\|").replace("<", "\\<")


def table():
    with open(SCHEMA) as f:
        schema = yaml.safe_load(f)
    lines = ["| key | type | range | meaning |", "|---|---|---|---|"]
    for key, kind, allowed, meaning in rows(schema, schema):
        lines.append(f"| `{key}` | {cell(kind)} | {cell(allowed)} | {cell(meaning)} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    print(table(), end="")
