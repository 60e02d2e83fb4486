"""Input files are read with a bound: a map or instruction file that is a link to /dev/zero
(or a runaway pipe) is refused with its name before memory runs out."""
from __future__ import annotations

import io
import os

import pytest

from navplan.apps.instructions import read_instruction_file
from navplan.core.errors import NavplanError
from navplan.core.files import MAX_INPUT_BYTES, read_bounded
from navplan.maps.mapfile import load_map


def test_read_bounded_refuses_past_the_limit():
    assert read_bounded(io.BytesIO(b"abc"), limit=3) == b"abc"
    with pytest.raises(NavplanError, match="too big: more than 3 bytes"):
        read_bounded(io.BytesIO(b"abcd"), limit=3, what="map file")


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="needs /dev/zero")
def test_a_link_to_dev_zero_is_refused(tmp_path):
    link = tmp_path / "floor.yaml"
    link.symlink_to("/dev/zero")
    with pytest.raises(NavplanError) as e:
        load_map(link)
    assert "too big" in e.value.message and str(link) in str(e.value)
    with pytest.raises(NavplanError, match="too big"):
        read_instruction_file("/dev/zero")
    assert MAX_INPUT_BYTES >= 64 * 2**20          # far past any real map
