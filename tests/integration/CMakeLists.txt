# Multi-process tests
