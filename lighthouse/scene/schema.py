"""A JSON Schema of the scene file, generated from the model the loader uses (``lighthouse schema``).

``msgspec.json.schema`` gives the structure, types, ranges, enums, descriptions and most defaults;
the rest is post-processing, each step for a reason:

- the Scene definition becomes the root, with ``$schema`` (draft 2020-12), ``$id`` and a title, so the
  file stands alone;
- a default made by a ``default_factory`` (msgspec leaves it out) is added from the factory;
- the tag of a union's default member (an outline's ``method``, hull) is optional, with its default;
- a light's ``type`` (an outline's ``method``) gets a description (msgspec gives the tag field an
  enum only), and the OpenAPI ``discriminator`` is dropped: it is no JSON Schema keyword, and each
  branch's tag enum already tells the branches apart;
- fixed-length tuples lose ``items: false``. Editors whose validator reads schemas as draft-07 (the
  YAML extension of VS Code, among others) ignore ``prefixItems`` and read ``items: false`` as "no
  item allowed", which would mark every vector an error. A tuple whose items share one schema
  (every tuple in the model today) says it with ``items``, which both drafts read alike.

What the schema cannot say stays with ``validate.py`` (cross-key checks such as near < far) and the
resolver (files, meshes, context limits); JSON has no non-finite numbers to exclude.
"""

from __future__ import annotations

import json
from typing import Any

import msgspec
import msgspec.inspect as mi

from lighthouse.scene import model

DRAFT = "https://json-schema.org/draft/2020-12/schema"
SCHEMA_ID = "urn:lighthouse:scene"  # a name, not a place: the schema travels in docs/ and in the output
TITLE = "lighthouse scene"
DESCRIPTION = (
    "A lighthouse scene file (YAML). Only `objects` is required; unknown keys are errors. "
    "Generated from lighthouse/scene/model.py by `lighthouse schema`."
)


def scene_schema() -> dict[str, Any]:
    """The scene file's JSON Schema (draft 2020-12) as a JSON-ready dict."""
    raw = msgspec.json.schema(model.Scene)
    defs: dict[str, Any] = raw["$defs"]
    _add_factory_defaults(defs)
    _describe_tags(defs)
    _optional_default_tags(defs)
    for node in defs.values():
        _simplify_tuples(node)
    root_name = raw["$ref"].rsplit("/", 1)[1]
    root = defs.pop(root_name)
    if f'"#/$defs/{root_name}"' in json.dumps(defs):  # referenced from within: keep it a definition
        defs[root_name], root = root, {"$ref": raw["$ref"]}
    root = {k: v for k, v in root.items() if k != "title"}
    head = {"$schema": DRAFT, "$id": SCHEMA_ID, "title": TITLE, "description": DESCRIPTION}
    # Through JSON and back: msgspec gives tuple defaults as tuples, which no validator takes for an array.
    return msgspec.json.decode(msgspec.json.encode({**head, **root, "$defs": defs}))


def schema_text() -> str:
    """The schema as the file ``docs/scene.schema.json`` holds it (indented, one trailing newline)."""
    return json.dumps(scene_schema(), indent=2, ensure_ascii=False) + "\n"


def _structs(t: mi.Type, found: dict[str, mi.StructType]) -> dict[str, mi.StructType]:
    """Every struct reachable from ``t``, by class name (msgspec's name of its definition)."""
    if isinstance(t, mi.StructType):
        if t.cls.__name__ in found:
            return found
        found[t.cls.__name__] = t
        for f in t.fields:
            _structs(f.type, found)
    elif isinstance(t, mi.Metadata):
        _structs(t.type, found)
    elif isinstance(t, mi.UnionType):
        for u in t.types:
            _structs(u, found)
    elif isinstance(t, (mi.ListType, mi.SetType, mi.FrozenSetType, mi.VarTupleType)):
        _structs(t.item_type, found)
    elif isinstance(t, mi.TupleType):
        for u in t.item_types:
            _structs(u, found)
    elif isinstance(t, mi.DictType):
        _structs(t.value_type, found)
    return found


def _add_factory_defaults(defs: dict[str, Any]) -> None:
    for name, struct in _structs(mi.type_info(model.Scene), {}).items():
        props = defs[name]["properties"]
        for f in struct.fields:
            if f.default_factory is not msgspec.NODEFAULT:
                props[f.encode_name].setdefault("default", msgspec.to_builtins(f.default_factory()))


def _discriminators(node: Any) -> list[dict[str, Any]]:
    """Remove every ``discriminator`` keyword under ``node``; return them."""
    found = []
    if isinstance(node, dict):
        if "discriminator" in node:
            found.append(node.pop("discriminator"))
        for v in node.values():
            found += _discriminators(v)
    elif isinstance(node, list):
        for v in node:
            found += _discriminators(v)
    return found


def _describe_tags(defs: dict[str, Any]) -> None:
    """Give each tagged branch's tag property (a bare enum from msgspec) a description."""
    for disc in _discriminators(defs):
        *others, last = disc["mapping"]
        text = f"which kind: {', '.join(others)} or {last}; each kind has its own keys"
        for ref in disc["mapping"].values():
            tag = defs[ref.rsplit("/", 1)[1]]["properties"][disc["propertyName"]]
            tag.setdefault("description", text)


def _optional_default_tags(defs: dict[str, Any]) -> None:
    """The member a union names its default (an outline without ``method`` is a hull: load.py inserts
    it) does not require its tag; every other member still does, so the branches stay apart."""
    for name, struct in _structs(mi.type_info(model.Scene), {}).items():
        if struct.tag is not None and getattr(struct.cls, "tag_default", None) == struct.tag:
            node = defs[name]
            node["required"] = [k for k in node.get("required", ()) if k != struct.tag_field]
            if not node["required"]:
                del node["required"]
            node["properties"][struct.tag_field]["default"] = struct.tag


def _simplify_tuples(node: Any) -> None:
    """Fixed-length tuples in a form draft-07 readers take the same way (see the module's docstring)."""
    if isinstance(node, dict):
        items = node.get("prefixItems")
        if items is not None and node.get("items") is False and node.get("maxItems") == len(items):
            del node["items"]  # implied by maxItems
            if all(item == items[0] for item in items):
                kept = {("items" if k == "prefixItems" else k): v for k, v in node.items()}
                kept["items"] = items[0]
                node.clear()
                node.update(kept)
        for v in node.values():
            _simplify_tuples(v)
    elif isinstance(node, list):
        for v in node:
            _simplify_tuples(v)
