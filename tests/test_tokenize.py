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


# ----------------------------------------------------------------- Unicode normalisation

@pytest.mark.parametrize("text", [
    "Ex\u200bit the office",          # zero-width space inside a word
    "Ex\u00adit the office",          # soft hyphen
    "\ufeffExit the office",          # byte-order mark
    "Ｅｘｉｔ　ｔｈｅ　ｏｆｆｉｃｅ",      # fullwidth letters and ideographic spaces
    "Ex\x01it the\x00 office",        # control characters
    "Exit\tthe\r\noffice",            # separating controls are spaces
    "E\u0301xit the office",          # a combining accent
    "Éxit the office",               # the same, precomposed
    "Exit the \u202eoffice",          # a right-to-left override
])
def test_normalisation_reads_disguised_text_as_plain(text):
    from navplan.data.tokenize import tokenize
    assert tokenize(text) == ["exit", "the", "office"]


def test_non_latin_words_stay_whole_and_are_shown_escaped_only_when_hidden():
    from navplan.data.tokenize import shown, tokenize
    assert tokenize("Straße 3") == ["straße", "3"]
    assert tokenize("привет мир") == ["привет", "мир"]
    assert shown("straße") == "straße"
    assert shown("abc\u202e") == "abc\\u202e"          # would reorder the line: escaped
    assert shown("שלום") == "\\u05e9\\u05dc\\u05d5\\u05dd"   # right-to-left letters too
    assert shown("office") == "office"


def test_unknown_words_in_warnings_are_escaped(tmp_path):
    from conftest import EXAMPLES, tiny_checkpoint
    from navplan.api import Navigator
    nav = Navigator.load(tiny_checkpoint(tmp_path / "m.pt"))
    r = nav.translate("go out \u05e9\u05dc\u05d5\u05dd left", str(EXAMPLES / "floor.json"), "O-0")
    words = [w for w in r.warnings if w.startswith("word(s) unknown")]
    assert words and "\\u05e9" in words[0] and "\u05e9" not in words[0]
    plain = nav.translate("go out left", str(EXAMPLES / "floor.json"), "O-0")
    zero_width = nav.translate("go o\u200but le\u200bft", str(EXAMPLES / "floor.json"), "O-0")
    assert zero_width.tokens == plain.tokens and zero_width.behaviors == plain.behaviors
