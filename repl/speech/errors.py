"""The one kind of error speech code raises: its message is meant for the person, never a traceback."""


class SpeechError(Exception):
    """Something speech cannot do; str(err) says what and, where there is one, what to do about it."""
