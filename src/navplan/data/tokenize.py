"""Instruction tokenization as in Zang et al. (2018).

Lower-case; split ``office-12`` / ``office12`` into ``office 12``; split punctuation; fix the
typos their pre-processing fixes. No lemmatizer: NLTK's WordNet needs a download, and the
GloVe vocabulary already covers inflected forms, so tokens are kept as written.
"""
from __future__ import annotations

import re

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
_WORD_NUMBER = re.compile(r"([a-z]+)-?(\d+)")  # office-12, office12 -> office 12
_TOKEN = re.compile(r"[a-z]+|\d+|[^\sa-z\d]")


def tokenize(text: str) -> list[str]:
    """Return the instruction's tokens. An empty list means there was nothing to translate."""
    s = text.lower()
    for pattern, repl in _PRE_FIXES:
        s = pattern.sub(repl, s)
    s = _WORD_NUMBER.sub(r"\1 \2", s)
    tokens: list[str] = []
    for tok in _TOKEN.findall(s):
        fixed = TYPO_FIXES.get(tok, tok)
        tokens.extend(fixed.split())
    return tokens
