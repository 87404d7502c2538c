"""Fuzz corpus: every input gets one of the documented answers, never a traceback or a hang."""
