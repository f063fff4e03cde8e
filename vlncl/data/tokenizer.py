"""Word-level tokenizer: lower-cased, punctuation split off, a vocabulary built from train only."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

from ..errors import VlnclError
from ..io import atomic_write_text

PAD, UNK, CLS, SEP = "<pad>", "<unk>", "<cls>", "<sep>"
SPECIALS = (PAD, UNK, CLS, SEP)
_TOKEN = re.compile(r"[a-z0-9]+(?:'[a-z]+)?|[^\sa-z0-9]")


def split_words(text: str) -> list[str]:
    """'Walk past the TV-stand, then stop.' -> ['walk', 'past', 'the', 'tv', '-', 'stand', ',', 'then', 'stop', '.']"""
    return _TOKEN.findall(text.lower())


class Tokenizer:
    """Maps instructions to ids: ``<cls> words... <sep>``, unknown words to ``<unk>``, at most ``max_length`` ids."""

    def __init__(self, vocab: list[str], max_length: int = 80):
        if list(vocab[: len(SPECIALS)]) != list(SPECIALS):
            raise VlnclError(f"a vocabulary must start with {', '.join(SPECIALS)}")
        if max_length < 3:
            raise VlnclError("max_length must be at least 3 (<cls>, a word, <sep>)")
        self.vocab = list(vocab)
        self.index = {}
        for i, w in enumerate(self.vocab):
            if not w or w != w.strip():
                raise VlnclError(f"line {i + 1}: {w!r} is not a word (empty, or with spaces around it)")
            if w in self.index:
                raise VlnclError(f"line {i + 1}: word {w!r} is listed twice (also line {self.index[w] + 1})")
            self.index[w] = i
        self.max_length = max_length
        self.pad_id, self.unk_id, self.cls_id, self.sep_id = (self.index[s] for s in SPECIALS)

    @classmethod
    def build(cls, texts, min_count: int = 1, max_length: int = 80) -> "Tokenizer":
        """Vocabulary from ``texts`` (train instructions): most frequent first, ties alphabetical."""
        counts = Counter(w for t in texts for w in split_words(t))
        words = sorted((w for w, c in counts.items() if c >= min_count), key=lambda w: (-counts[w], w))
        return cls(list(SPECIALS) + words, max_length)

    def __len__(self) -> int:
        return len(self.vocab)

    def encode(self, text: str) -> list[int]:
        ids = [self.index.get(w, self.unk_id) for w in split_words(text)][: self.max_length - 2]
        return [self.cls_id] + ids + [self.sep_id]

    def decode(self, ids) -> str:
        return " ".join(self.vocab[i] for i in ids if i not in (self.pad_id, self.cls_id, self.sep_id))

    def pad(self, seqs: list[list[int]]) -> list[list[int]]:
        n = max((len(s) for s in seqs), default=0)
        return [s + [self.pad_id] * (n - len(s)) for s in seqs]

    def save(self, path: str | Path) -> None:
        atomic_write_text(path, "".join(w + "\n" for w in self.vocab))

    @classmethod
    def load(cls, path: str | Path, max_length: int = 80) -> "Tokenizer":
        path = Path(path)
        if not path.is_file():
            raise VlnclError(f"{path}: vocabulary not found (made by 'vlncl make-episodes')")
        try:
            words = path.read_text(encoding="utf-8").splitlines()
        except UnicodeDecodeError as e:
            raise VlnclError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start}); expected a vocabulary, "
                             "one word a line") from None
        try:
            return cls(words, max_length)
        except VlnclError as e:
            raise VlnclError(f"{path}: {e}") from None
