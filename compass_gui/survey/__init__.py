"""The procedures as plain, Qt-free flows: what to ask, what to check, what to say."""
