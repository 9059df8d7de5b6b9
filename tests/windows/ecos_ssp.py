"""Builds the SSP that ecos runs on both sides (tests/windows/ecos.sh): the project's
SSD template (ssp/stewart.ssd, Trajectory -> CONTROLLER -> StewartPlatform) with the
release FMUs (linux64 + win64) as resources and the heave test's parameters.

    python3 ecos_ssp.py SSD CONTROLLER FMU_DIR OUT.ssp

ecos's command line applies one ParameterSet, the one --parameterSet names, so every
component's inline set is renamed to "ecos". Standard library only.
"""

import re
import sys
import zipfile


def main():
    ssd_path, controller, fmu_dir, out = sys.argv[1:5]
    ssd = open(ssd_path, encoding="utf-8").read()
    template = 'source="resources/AFLC.fmu"'
    if template not in ssd:
        sys.exit(f"{ssd_path}: no controller component with {template}")
    ssd = ssd.replace(template, f'source="resources/{controller}.fmu"')
    ssd = re.sub(r'(<ssv:ParameterSet\b[^>]*\bname=")[^"]*(")', r"\1ecos\2", ssd)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for fmu in re.findall(r'source="resources/([^"]+)\.fmu"', ssd):
            z.write(f"{fmu_dir}/{fmu}.fmu", f"resources/{fmu}.fmu")


if __name__ == "__main__":
    main()
