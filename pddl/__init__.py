"""The VKC planning domain (PDDL): package data of smmp."""
