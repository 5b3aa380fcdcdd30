# protocol library: see protocol/README or docs/protocol.md
