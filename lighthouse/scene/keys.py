"""The scene-key reference (key, type, default, meaning), generated from the model's own descriptions."""

from __future__ import annotations

import typing

import msgspec

from lighthouse.scene import model


def _describe(t) -> tuple[str, str]:
    """(type text, description) of an annotation, unwrapping Annotated and Optional."""
    desc = ""
    if typing.get_origin(t) is typing.Annotated:
        for meta in t.__metadata__:
            if isinstance(meta, msgspec.Meta) and meta.description and meta.description != "number":
                desc = desc or meta.description
        return _describe(t.__origin__)[0], desc
    origin, args = typing.get_origin(t), typing.get_args(t)
    if origin is typing.Literal:
        return " \\| ".join(args), desc
    if origin in (typing.Union, getattr(__import__("types"), "UnionType", None)):
        return " or ".join(_describe(a)[0] for a in args), desc
    if origin is tuple:
        return f"[{', '.join(_describe(a)[0] for a in args)}]", desc
    if origin is list:
        return f"list of {_describe(args[0])[0]}", desc
    if t is type(None):
        return "null", desc
    names = {"float": "number", "int": "integer", "str": "string", "bool": "true \\| false"}
    name = getattr(t, "__name__", str(t))
    return names.get(name, name), desc


def _default(f: msgspec.structs.FieldInfo, desc: str) -> str:
    if f.default is not msgspec.NODEFAULT:
        value = f.default
    elif f.default_factory is not msgspec.NODEFAULT:
        value = f.default_factory()
    else:
        return "required"
    if isinstance(value, msgspec.Struct):
        return "see below"
    if value is None:
        return "auto" if "default:" in desc else "none"
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in value) + "]"
    if isinstance(value, bool):
        return str(value).lower()
    return f"{value:g}" if isinstance(value, float) else str(value)


SECTIONS = [
    ("", model.Scene),
    ("camera.", model.Camera),
    ("lights[].", model.PointLight),
    ("lights[].", model.DirectionalLight),
    ("lights[].", model.SpotLight),
    ("objects[].", model.Object),
    ("objects[].material.", model.Material),
    ("shading.", model.Shading),
    ("render.", model.Render),
]


def key_rows() -> list[tuple[str, str, str, str]]:
    hints_cache = {}
    rows = []
    for prefix, struct in SECTIONS:
        hints = hints_cache.setdefault(struct, typing.get_type_hints(struct, include_extras=True))
        tag = struct.__struct_config__.tag
        if isinstance(tag, str):
            rows.append((f"{prefix}type", tag, "required", f"a {tag} light has the keys below"))
        for f in msgspec.structs.fields(struct):
            type_text, desc = _describe(hints[f.name])
            key = f"{prefix}{f.name}" + (f" ({tag})" if isinstance(tag, str) else "")
            rows.append((key, type_text, _default(f, desc), desc))
    return rows


def key_table() -> str:
    lines = ["| key | type | default | meaning |", "| --- | --- | --- | --- |"]
    lines += [f"| `{k}` | {t} | {d} | {m} |" for k, t, d, m in key_rows()]
    return "\n".join(lines)
