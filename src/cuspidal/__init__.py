"""cuspidal: re-derivation of Baili, Wenger & Chablat (ICAR 2003)."""

__version__ = "0.1.0"
