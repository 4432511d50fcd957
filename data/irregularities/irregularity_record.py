"""Writes a record in Ferro's measured-irregularity format (docs/model-format.md, "Irregularity
files"): '#' comment lines, the header distance_m,value_mm, then one sample per `spacing` m from
0 to `length` m. Shared by the scripts of this folder that make records from a formula."""


def write_record(path, comments, length, spacing, value_mm):
    with open(path, "w") as f:
        for line in comments:
            f.write(f"# {line}\n")
        f.write("distance_m,value_mm\n")
        n = int(round(length / spacing))
        for i in range(n + 1):
            s = i * spacing
            f.write(f"{s:.2f},{value_mm(s):.4f}\n")
