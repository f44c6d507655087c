#!/usr/bin/env python3
"""Fails when a UI string has no German or Simplified Chinese translation.

Runs Qt's lupdate over app/workbench, app/render and the plugins' texts
(translations/plugin_strings.cpp) into scratch copies of the .ts files,
so a tr() string added to the code but not yet translated is caught as well as an entry
left "unfinished" in the committed files. Usage: check_translations.py SOURCE_DIR LUPDATE
"""
import pathlib
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

LANGUAGES = ("zh_CN", "de")


def untranslated(ts_path):
    """(context, source) of every message without a finished translation."""
    missing = []
    for context in ET.parse(ts_path).getroot().iter("context"):
        name = context.findtext("name", "")
        for message in context.iter("message"):
            translation = message.find("translation")
            numerus = message.get("numerus") == "yes"
            text = "".join(t.text or "" for t in translation.iter("numerusform")) if (
                numerus and translation is not None) else (translation.text or "" if
                                                           translation is not None else "")
            if translation is None or translation.get("type") in ("unfinished", "vanished",
                                                                  "obsolete") or not text:
                missing.append((name, message.findtext("source", "")))
    return missing


def main():
    source_dir = pathlib.Path(sys.argv[1])
    lupdate = sys.argv[2]
    sources = sorted(str(p) for folder in ("app/workbench", "app/render")
                     for p in (source_dir / folder).glob("*") if p.suffix in (".cpp", ".h"))
    sources.append(str(source_dir / "translations" / "plugin_strings.cpp"))  # plugins' texts
    failed = False
    with tempfile.TemporaryDirectory() as scratch:
        for lang in LANGUAGES:
            ts = pathlib.Path(scratch) / f"agrimap_{lang}.ts"
            shutil.copy(source_dir / "translations" / f"agrimap_{lang}.ts", ts)
            subprocess.run([lupdate, "-silent", "-no-obsolete", "-locations", "none",
                            "-I", str(source_dir / "app"), *sources, "-ts", str(ts)],
                           check=True)
            for context, source in untranslated(ts):
                print(f"FAIL: {lang}: no translation for {context}: {source!r}")
                failed = True
    if failed:
        print("Regenerate with `cmake --build build --target update_translations` and "
              "translate the entries marked unfinished in translations/*.ts.")
        return 1
    print(f"translations complete for {', '.join(LANGUAGES)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
