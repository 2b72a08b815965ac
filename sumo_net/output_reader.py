"""Reading SUMO's flat XML outputs (tripinfo, E1 detector intervals) fast.

SUMO writes these files itself: a configuration comment, a root element, then thousands of
attribute-only elements (``<interval .../>``, ``<personinfo ...>``/``<walk .../>``). An XML
parser builds an element object with every attribute for each of them; finding the elements
by a regular expression and only the attributes asked for by string search reads the same
values several times faster. Values are unescaped as XML attribute values are.

sumolib's readers are not used here (``benchmarks/bench_output_reader.py``, on the outputs of
a 1 h campus run: 2.7 MB of tripinfo, 1.7 MB of E1 intervals): ``sumolib.xml.parse`` (an
ElementTree object per element) takes about 18 times as long, ``sumolib.xml.parse_fast``
about twice as long, and the latter also needs the attributes in the file's order, one
element per line, skips an element that lacks one and leaves ``&amp;`` and the like escaped.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from pathlib import Path
from xml.sax.saxutils import unescape

_ENTITIES = {"&quot;": '"', "&apos;": "'"}


def attributes(path: Path, tag: str, names: Sequence[str], default: str = ""
               ) -> Iterator[tuple[str, ...]]:
    """The values of attributes ``names`` of every ``<tag ...>`` element of a SUMO output
    file, in file order (``default`` for an attribute an element lacks); nothing when the
    file does not exist.

    Parameters
    ----------
    path : Path
        A SUMO output file (its configuration comment, before the root element, is skipped).
    tag : str
        Element name, e.g. ``"interval"`` or ``"walk"``.
    names : sequence of str
        Attribute names.
    default : str
        The value of a missing attribute.
    """
    if not path.is_file():
        return
    text = path.read_text(encoding="utf-8")
    start = text.find("-->")  # the end of SUMO's configuration comment
    element = re.compile(rf"<{re.escape(tag)}(\s[^>]*)>")
    keys = [f' {n}="' for n in names]
    for m in element.finditer(text, start + 3 if start >= 0 else 0):
        body = m.group(1).replace("\n", " ").replace("\t", " ")
        values = []
        for key in keys:
            i = body.find(key)
            if i < 0:
                values.append(default)
                continue
            i += len(key)
            v = body[i:body.index('"', i)]
            values.append(unescape(v, _ENTITIES) if "&" in v else v)
        yield tuple(values)
