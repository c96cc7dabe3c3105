"""An error in a key that only a --set wrote is located at the option, not at a line of the file."""

from __future__ import annotations

import re

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import scene_from_text

TEXT = "camera: {fov: 40}\nobjects: [{mesh: sphere}]\n"


@pytest.mark.parametrize(
    ("assignment", "expected"),
    [
        ("foo.bar=1", "--set foo.bar: foo: unknown key 'foo'"),  # a mapping the option created
        ("shading.gooch.bb=1", "--set shading.gooch.bb: shading.gooch.bb: unknown key 'bb' (did you mean 'b'?)"),
        ("camera.fovv=1", "--set camera.fovv: camera.fovv: unknown key 'fovv' (did you mean 'fov'?)"),
    ],
)
def test_an_unknown_key_from_set_names_the_option(assignment, expected):
    with pytest.raises(SceneError) as exc:
        scene_from_text(TEXT, "s.yaml", [assignment])
    assert str(exc.value).startswith(expected), str(exc.value)


def test_a_key_of_the_file_under_a_set_still_points_at_the_file():
    with pytest.raises(SceneError) as exc:
        scene_from_text("camera: {fovv: 40}\nobjects: [{mesh: sphere}]\n", "s.yaml", ["camera.up=[0, 1, 0]"])
    assert str(exc.value).startswith("s.yaml:1:10: camera.fovv: unknown key 'fovv'"), str(exc.value)


@pytest.mark.parametrize(
    ("path", "fragment"),
    [
        ("¹", "unknown key '¹'"),  # str.isdigit took it for an index, and int() refused it
        ("objects[" + "9" * 5000 + "]", "expected a key path like"),  # past int()'s 4300 digits
        ("objects." + "9" * 30, "objects has no item named"),
    ],
)
def test_a_key_path_that_is_almost_an_index_is_a_located_error(path, fragment):
    with pytest.raises(SceneError, match=re.escape(fragment)):
        scene_from_text("objects: [{mesh: sphere}]\n", overrides=[f"{path}=1"])


@pytest.mark.parametrize(
    ("names", "asked", "said"),
    [
        (["ball", "floor"], "bal", "has no item named 'bal' (did you mean 'ball'?)"),
        (["rig", "arm"], "zzz", "has no item named 'zzz' (its items are named 'rig', 'arm')"),
        ([None], "ball", "has no item named 'ball' (none of its items has a name: give an index, [0])"),
    ],
)
def test_an_unknown_item_name_says_what_is_near_or_there(names, asked, said):
    """issue #25: `objects.bal.scale` had no did-you-mean."""
    from lighthouse.errors import SceneError
    from lighthouse.scene import scene_from_text

    objects = ", ".join("{mesh: sphere" + (f", name: {n}" if n else "") + "}" for n in names)
    with pytest.raises(SceneError) as info:
        scene_from_text(f"objects: [{objects}]\n", overrides=[f"objects.{asked}.scale=2"])
    assert str(info.value) == f"--set objects.{asked}.scale: objects {said}"
