"""Config loading: defaults in code, YAML overrides, one-line errors."""

import pytest

from riskplan.config import StrictModel, deep_merge, load_config
from riskplan.errors import UserError


class Inner(StrictModel):
    a: float = 1.0


class Outer(StrictModel):
    name: str = "x"
    inner: Inner = Inner()


def test_defaults_and_override(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("inner:\n  a: 3.5\n")
    cfg = load_config(Outer, f, overrides={"name": "y"})
    assert cfg.inner.a == 3.5 and cfg.name == "y"
    assert load_config(Outer).inner.a == 1.0


@pytest.mark.parametrize(
    "text, match",
    [("inner: {a: [}", "not valid YAML"), ("inner:\n  b: 1\n", "inner.b"), ("- 1\n- 2\n", "mapping"), ("inner: {a: abc}", "inner.a")],
)
def test_bad_config_is_one_line_user_error(tmp_path, text, match):
    f = tmp_path / "c.yaml"
    f.write_text(text)
    with pytest.raises(UserError, match=match) as exc:
        load_config(Outer, f)
    assert "\n" not in str(exc.value)


def test_missing_file_and_merge(tmp_path):
    with pytest.raises(UserError, match="not found"):
        load_config(Outer, tmp_path / "nope.yaml")
    assert deep_merge({"a": {"b": 1, "c": 2}}, {"a": {"b": 3}}) == {"a": {"b": 3, "c": 2}}
