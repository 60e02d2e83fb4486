"""Instruction tokenization as in Zang et al. (2018).

Text is normalised first (:func:`normalize`: NFKC, accents folded, format and control
characters dropped), so every interface reads ``Ex\\u200bit``, fullwidth ``Ｅｘｉｔ`` and ``Exit``
alike. Then: lower-case; split ``office-12`` / ``office12`` into ``office 12``; split punctuation; fix the
typos their pre-processing fixes. Tokens are kept as written unless a model was trained with
``Config.lemmatize`` (then :func:`lemmatize` runs on them when they are turned into ids). Zang
et al. lemmatize with NLTK's WordNet, whose data is a separate download; lemminflect ships its
tables in its package-index wheel, and its noun lemmas play the part of WordNet's default
(noun) lemmatization.
"""
from __future__ import annotations

import re
import unicodedata
from functools import lru_cache

# Whole-token typo fixes (Zang et al.'s list). Applied after lower-casing and splitting.
TYPO_FIXES = {
    "rom": "room",
    "roo": "room",
    "gout": "go out",
    "halway": "hallway",
    "offic": "office",
    "iffice": "office",
    "leftt": "left",
    "pas": "pass",
    "immeidately": "immediately",
}
# Fixes that must run on the raw text because the typo spans a hyphen: "office-o" means office 0.
_PRE_FIXES = [
    (re.compile(r"\boffice-o\b"), "office 0"),
    (re.compile(r"\bhall-o\b"), "hall 0"),
]
# office-12 -> office 12 (office12 splits anyway: letters and digits are tokens of their own).
# Lookarounds, not ``([a-z]+)-?(\d+)``: that pattern rescans a run of letters from each of its
# positions, so one 10,000-letter word took seconds (quadratic); this one is linear.
_WORD_HYPHEN_NUMBER = re.compile(r"(?<=[a-z])-(?=\d)")
# Letters of any script make one word (ASCII text tokenizes exactly as Zang et al.'s [a-z]+).
_TOKEN = re.compile(r"[^\W\d_]+|\d+|[^\sa-z\d]")
# digits and letters are split, so "3rd" comes out as 3, rd: readers of ordinals join the pair
ORDINAL_SUFFIXES = frozenset({"st", "nd", "rd", "th"})
# Control characters that separate words; every other control (and format) character is dropped.
_SPACING_CONTROLS = frozenset("\t\n\r\x0b\x0c\x1c\x1d\x1e\x1f\x85")
# Shown escaped in messages: characters that are invisible or reorder the line around them.
_HIDDEN_BIDI = frozenset(("R", "AL", "RLE", "RLO", "LRE", "LRO", "PDF", "RLI", "LRI", "FSI", "PDI"))


def normalize(text: str) -> str:
    """The text every interface tokenizes: NFKC (fullwidth letters, ligatures), accents folded
    (``café`` and ``cafe\\u0301`` read ``cafe``, a word the model may know), format characters
    (zero-width, direction overrides) and control characters dropped; the word-separating
    controls (TAB, newlines) become spaces. ASCII text is unchanged."""
    if text.isascii() and text.isprintable():
        return text
    s = unicodedata.normalize("NFKD", text)
    kept = []
    for c in s:
        cat = unicodedata.category(c)
        if c in _SPACING_CONTROLS:
            kept.append(" ")
        elif cat not in ("Mn", "Cf", "Cc", "Cs", "Co", "Cn"):
            kept.append(c)
    return unicodedata.normalize("NFKC", "".join(kept))


SHOWN_CHARS = 60   # a token longer than this is cut in messages (a 20,000-letter "word")


def shown(token: str, limit: int = SHOWN_CHARS) -> str:
    """A token as a message may print it: each character that is invisible or would reorder
    the terminal line escaped (``\\u202e``), the others as they are; past ``limit``
    characters cut, with its length (one line must not carry a whole overlong input)."""
    if len(token) > limit:
        return f"{shown(token[:limit], limit)}... ({len(token):,} characters)"
    if token.isascii() and token.isprintable():
        return token
    return "".join(c if c.isprintable() and unicodedata.bidirectional(c) not in _HIDDEN_BIDI
                   else c.encode("unicode_escape").decode("ascii") for c in token)


def tokenize(text: str) -> list[str]:
    """Return the instruction's tokens. An empty list means there was nothing to translate."""
    s = normalize(text).lower()
    for pattern, repl in _PRE_FIXES:
        s = pattern.sub(repl, s)
    s = _WORD_HYPHEN_NUMBER.sub(" ", s)
    tokens: list[str] = []
    for tok in _TOKEN.findall(s):
        fixed = TYPO_FIXES.get(tok, tok)
        tokens.extend(fixed.split())
    return tokens


def lemmatize(tokens: list[str]) -> list[str]:
    """Each token's noun lemma (``doors`` -> ``door``); words that are no noun stay as they are
    (WordNet's noun lemmatizer would turn ``was`` into ``wa``)."""
    return [_lemma(t) for t in tokens]


@lru_cache(maxsize=100_000)
def _lemma(token: str) -> str:
    from lemminflect import getLemma  # imported on first use: most models never lemmatize
    lemmas = getLemma(token, upos="NOUN", lemmatize_oov=False)
    return lemmas[0] if lemmas else token
