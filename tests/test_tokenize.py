"""The tokenizer: Zang et al.'s pre-processing (lower-case, split numbers, punctuation, typos)."""
import pytest

from navplan.data.tokenize import TYPO_FIXES, tokenize


@pytest.mark.parametrize("text, tokens", [
    ("office-12", ["office", "12"]),
    ("office12", ["office", "12"]),
    ("Office-12", ["office", "12"]),
    ("Room-0 is on the left.", ["room", "0", "is", "on", "the", "left", "."]),
    ("Go out, turn left; then right!", ["go", "out", ",", "turn", "left", ";", "then", "right", "!"]),
    ("(the bike)", ["(", "the", "bike", ")"]),
    ("office-o", ["office", "0"]),
    ("Enter office-o now", ["enter", "office", "0", "now"]),
    ("hall-o", ["hall", "0"]),
    ("Hall-O.", ["hall", "0", "."]),
    ("", []),
    ("   \t ", []),
])
def test_tokenize_cases(text, tokens):
    assert tokenize(text) == tokens


@pytest.mark.parametrize("typo, fixed", sorted(TYPO_FIXES.items()))
def test_each_typo_fix(typo, fixed):
    # alone, capitalised, and inside a sentence with punctuation next to it
    assert tokenize(typo) == fixed.split()
    assert tokenize(typo.capitalize()) == fixed.split()
    assert tokenize(f"then {typo}, ok") == ["then", *fixed.split(), ",", "ok"]


def test_typo_fixes_are_whole_token_only():
    # "rom" inside a longer word is not a typo for "room"
    assert tokenize("from roman") == ["from", "roman"]
    assert tokenize("pass") == ["pass"]
    assert tokenize("officer") == ["officer"]


def test_office_o_not_confused_with_words():
    assert tokenize("office-one") == ["office", "-", "one"]
