"""Ids that look like other ids: a Latin ``O-1`` beside a Cyrillic ``О-1`` reads the same to a
person and differs to every program, so "office 1" or ``--to O-1`` finds one of them, or none.
A map check says so (every format: layout and graph documents, ``.graph`` lines, Route Server
graphs), naming both ids and where they are, and refuses ids with characters nobody sees.

- **Invisible characters** (Unicode format characters, category Cf: zero-width space and
  joiners, the bidi controls that reorder what follows, a soft hyphen, a byte order mark) in an
  id are an error: two ids that print alike may then differ, and a bidi control makes an error
  message lie about the id.
- **Lookalikes**: two ids whose :func:`skeleton` is the same are a warning. The skeleton is the
  id in NFKC (fullwidth ``Ｏ-１`` is ``O-1``) with the Cyrillic and Greek letters of
  :data:`LOOKALIKE` drawn as their Latin twins.
- **One id alone** that mixes scripts (Latin and Cyrillic letters in one word), or whose every
  letter only looks Latin (Cyrillic ``О-1`` with no Latin ``O-1`` beside it: the words "office
  1" typed on a Latin keyboard do not name it), is a warning too.
"""
from __future__ import annotations

import unicodedata
from typing import Iterable

# Why a hand table and not Unicode's confusables.txt (UTS #39): that is ~6,500 entries and a
# data file or dependency to keep; the lookalikes a keyboard layout or a copy-paste puts into a
# room id are these Cyrillic and Greek letters, drawn in every common font as the Latin ones.
LOOKALIKE = {
    # Cyrillic small а е о р с у х і ј ѕ
    "\u0430": "a", "\u0435": "e", "\u043e": "o", "\u0440": "p", "\u0441": "c", "\u0443": "y",
    "\u0445": "x", "\u0456": "i", "\u0458": "j", "\u0455": "s",
    # Cyrillic capital А В Е К М Н О Р С Т Х, and І Ј Ѕ
    "\u0410": "A", "\u0412": "B", "\u0415": "E", "\u041a": "K", "\u041c": "M", "\u041d": "H",
    "\u041e": "O", "\u0420": "P", "\u0421": "C", "\u0422": "T", "\u0425": "X", "\u0406": "I",
    "\u0408": "J", "\u0405": "S",
    # Greek capital Α Β Ε Ζ Η Ι Κ Μ Ν Ο Ρ Τ Υ Χ, small ο ν
    "\u0391": "A", "\u0392": "B", "\u0395": "E", "\u0396": "Z", "\u0397": "H", "\u0399": "I",
    "\u039a": "K", "\u039c": "M", "\u039d": "N", "\u039f": "O", "\u03a1": "P", "\u03a4": "T",
    "\u03a5": "Y", "\u03a7": "X", "\u03bf": "o", "\u03bd": "v",
}
# Scripts one word may mix without looking like another (UTS #39's "highly restrictive" sets:
# Japanese writes Han with kana, Korean Han with Hangul; Latin goes with each).
MIXABLE = (frozenset({"LATIN", "HAN", "HIRAGANA", "KATAKANA"}),
           frozenset({"LATIN", "HAN", "BOPOMOFO"}), frozenset({"LATIN", "HAN", "HANGUL"}))
_SCRIPT_WORDS = {"CJK": "HAN"}


def skeleton(name: str) -> str:
    """What ``name`` looks like: NFKC (fullwidth and other compatibility forms folded), format
    characters dropped, :data:`LOOKALIKE` letters as Latin. Two ids of one skeleton look alike."""
    folded = unicodedata.normalize("NFKC", name)
    return "".join(LOOKALIKE.get(c, c) for c in folded if unicodedata.category(c) != "Cf")


def _char(c: str) -> str:
    return f"{unicodedata.name(c, 'an unnamed character')} (U+{ord(c):04X})"


def invisible(name: str) -> str | None:
    """Why ``name`` cannot be an id because of a character nobody sees, or None."""
    for i, c in enumerate(name, 1):
        if unicodedata.category(c) == "Cf":
            return (f"contains an invisible character, {_char(c)}, at character {i}: two ids "
                    "that print alike would differ (remove it)")
    return None


def _script(c: str) -> str | None:
    """A letter's script, from its Unicode name (LATIN, CYRILLIC, GREEK, HAN, ...); None for
    digits, punctuation and the like, which every script shares."""
    if not unicodedata.category(c).startswith("L"):
        return None
    words = unicodedata.name(c, "").split()
    words = [w for w in words if w not in ("FULLWIDTH", "HALFWIDTH", "MATHEMATICAL")]
    return _SCRIPT_WORDS.get(words[0], words[0]) if words else None


def lookalike_chars(name: str) -> str:
    """The characters of ``name`` that only look like their skeleton's, with their places."""
    out = []
    for i, c in enumerate(name, 1):
        if c in LOOKALIKE or (ord(c) > 127 and unicodedata.normalize("NFKC", c) != c):
            out.append(f"{_char(c)} at character {i}")
    return ", ".join(out[:3]) + (f" and {len(out) - 3} more" if len(out) > 3 else "")


def mixed_scripts(name: str) -> list[str]:
    """The scripts ``name`` mixes where they are not a usual mix (Latin with Cyrillic), else []."""
    scripts = sorted({s for c in unicodedata.normalize("NFKC", name) if (s := _script(c))})
    if len(scripts) < 2 or any(set(scripts) <= ok for ok in MIXABLE):
        return []
    return scripts


def lookalike_warnings(ids: Iterable[tuple[str, tuple]], line_of=None
                       ) -> list[tuple[str, tuple, str]]:
    """(message, path, token) for each id of ``ids`` ((id, JSON path), in document order) that
    looks like an earlier one, mixes scripts, or only looks Latin; ``line_of``: path -> line,
    for the message to say where the earlier one is. At most one warning an id."""
    line_of = line_of or (lambda path: None)
    first: dict[str, tuple[str, tuple]] = {}
    out = []
    for name, path in ids:
        if not isinstance(name, str) or invisible(name):    # an error of check_ids
            continue
        sk = skeleton(name)
        twin = first.get(sk)
        if twin is not None and twin[0] != name:
            line = line_of(twin[1])
            where = f" (line {line})" if line else ""
            odd = name if not name.isascii() else twin[0]     # the one that only looks Latin
            out.append((f"ids {twin[0]}{where} and {name} look alike but differ: {odd} has "
                        f"{lookalike_chars(odd) or 'other characters'}; \"{sk}\" or a name such as "
                        "\"office 1\" cannot tell them apart: rename one", path, name))
            continue
        first.setdefault(sk, (name, path))
        if name.isascii():
            continue
        mixed = mixed_scripts(name)
        if mixed:
            out.append((f"id {name} mixes scripts ({', '.join(s.title() for s in mixed)}): "
                        f"{lookalike_chars(name) or 'letters of several alphabets'}; it looks like "
                        f"\"{sk}\" but is not (type it in one alphabet)", path, name))
        elif sk != name and sk.isascii():
            out.append((f"id {name} looks like \"{sk}\" but is written with {lookalike_chars(name)}: "
                        f"words or requests that say \"{sk}\" will not name it (rename it "
                        f"{sk})", path, name))
    return out


def check_ids(ids: Iterable[tuple[str, tuple]], ck) -> None:
    """Report into ``ck`` (a :class:`~navplan.maps.problems.Problems`) every id of ``ids``
    ((id, JSON path)) with an invisible character (an error) or that looks like another
    (a warning)."""
    ids = list(ids)
    seen = set()
    for name, path in ids:
        why = invisible(name) if isinstance(name, str) and name not in seen else None
        seen.add(name)
        if why:
            ck.error(f"id {why}", path, token=name)
    for message, path, token in lookalike_warnings(ids, ck.find_line):
        ck.warning(message, path, token=token)
