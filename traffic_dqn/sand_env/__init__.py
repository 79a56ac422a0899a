"""The original program's sand map: the env, its maps and its renderer."""
