# Packaging (desktop entry, metainfo, CPack) is filled in by the packaging issue.
