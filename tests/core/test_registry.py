"""The registry shared by every family: lookup, labels, one-line errors for unknown and duplicate names."""

import pytest
from pydantic import BaseModel

from riskplan.errors import UserError
from riskplan.registry import Registry


class _Options(BaseModel):
    size: int = 3


def _family() -> Registry[str]:
    family: Registry[str] = Registry("widget")

    @family.register("big", label="Big widget", config=_Options)
    def _big(options: _Options) -> str:
        return "big" * options.size

    @family.register("plain")
    def _plain() -> str:
        return "plain"

    return family


def test_entries_build_with_their_config_and_label():
    family = _family()
    assert family.names() == ["big", "plain"]
    assert family.build("big", _Options(size=2)) == "bigbig"
    assert family.get("big").config is _Options and family.get("plain").config is None
    assert family.label("big") == "Big widget" and family.label("plain") == "plain"
    assert family.label("unregistered") == "unregistered"
    assert "plain" in family and "other" not in family


def test_unknown_name_lists_the_known_ones():
    with pytest.raises(UserError, match=r"unknown widget 'small': choose one of big, plain"):
        _family().get("small")


def test_registering_a_name_twice_is_a_bug():
    family = _family()
    with pytest.raises(ValueError, match="registered twice"):
        family.register("big")(lambda: "again")
