#!/usr/bin/env python3
"""Writes the scope-reader test fixtures in this folder (run it from anywhere; output is
byte-for-byte deterministic). Each fixture imitates one instrument's CSV layout with a few
samples whose values are simple functions of the sample index, so the tests can state the
expected numbers independently of the reader. README.md says what each file is for."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, lines, eol="\n", bom=False):
    text = eol.join(lines) + eol
    data = (b"\xef\xbb\xbf" if bom else b"") + text.encode("utf-8")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


# --- Tektronix TDS/TBS: one file per channel, metadata in columns 1-2 beside the samples.
def tek_time(i, t):
    # The scope pads its first 18 rows with blanks and the rest with zeros: "  -0.0193", "-00.0189".
    if i < 18:
        return "%17.12f" % t
    return ("-%015.12f" % -t) if t < 0 else ("%015.12f" % t)


def tek_tds(name, source, values, eol, rows=None):
    n = len(values)
    meta = [("Record Length", "%e" % (rows if rows is not None else n)),
            ("Sample Interval", "1.000000e-06"), ("Trigger Point", "5.000000000000e+00"),
            ("", ""), ("", ""), ("", ""),
            ("Source", source), ("Vertical Units", "V"), ("Vertical Scale", "5.000000e-02"),
            ("Vertical Offset", "0.000000e+00"), ("Horizontal Units", "s"),
            ("Horizontal Scale", "2.500000e-06"), ("Pt Fmt", "Y"), ("Yzero", "0.000000e+00"),
            ("Probe Atten", "1.000000e+00"), ("Model Number", "TBS1052B"),
            ("Serial Number", "C010101"), ("Firmware Version", "FV:v4.00")]
    lines = []
    for i, v in enumerate(values):
        key, value = meta[i] if i < len(meta) else ("", "")
        lines.append("%s,%s,,%s,%9.5f," % (key, value, tek_time(i, (i - 5) * 1e-6), v))
    write(name, lines, eol)


tx = [0.08 * (i % 5) - 0.16 for i in range(20)]   # -0.16 ... 0.16
rx = [0.001 * i for i in range(20)]                 # 0.000 ... 0.019
tek_tds("F0007CH1.CSV", "CH1", tx, "\r\n")
tek_tds("f0007ch2.csv", "CH2", rx, "\n")
tek_tds("bad_record_length.CSV", "CH1", tx[:19], "\r\n", rows=20)

# --- Tektronix MSO/DPO: key/value block, "TIME,CH1,CH2", then samples.
write("tek_mso54_2ch.csv", [
    "Model,MSO54", "Firmware Version,1.28.2.7", ",",
    "Waveform Type,ANALOG,ANALOG", "Point Format,Y,Y", "Horizontal Units,S,S",
    "Horizontal Scale,1e-06,1e-06", "Horizontal Delay,0,0", "Sample Interval,2e-07,2e-07",
    "Record Length,10,10", "Gating,0.0% to 100.0%,0.0% to 100.0%", "Probe Attenuation,1,1",
    "Vertical Units,V,V", "Vertical Offset,0,0", "Vertical Scale,0.5,0.05",
    "Vertical Position,0,0", "Zero Index,4", ",,", "Label,TX,RX", "TIME,CH1,CH2"] +
    ["%.7e,%g,%g" % (-8e-7 + i * 2e-7, 0.5 * i, -0.002 * i) for i in range(10)], "\r\n")

# --- Keysight InfiniiVision: names, units, engineering notation, a bus column, a short CH2.
def eng(x, digits=5):
    if x == 0:
        return "+0.0E+00"
    exp = 0
    m = abs(x)
    while m >= 1000:
        m /= 1000; exp += 3
    while m < 1:
        m *= 1000; exp -= 3
    return "%s%.*fE%+03d" % ("-" if x < 0 else "+", digits, m, exp)


rows = ["x-axis,1,2,BUS1", "second,Volt,Volt,"]
ch2 = ["-402.01005E-06", "+0.0E+00", "-201.00502E-06", "-0.0E+00"]
for i in range(8):
    rows.append("%s,%s,%s,%X" % (eng(-2e-6 + i * 1e-8), eng((i + 1) * 1e-3), ch2[i % 4], 16 + i))
for i in range(8, 10):  # CH2's record ended: empty cells to the end
    rows.append("%s,%s,,%X" % (eng(-2e-6 + i * 1e-8), eng((i + 1) * 1e-3), 16 + i))
write("keysight_2ch_bus.csv", rows)

# --- Rigol: sample numbers, time from Start/Increment; variants without X and with times in X.
write("rigol_sequence.csv", ["X,CH1,CH2,Start,Increment,",
                             "Sequence,Volt,Volt,-1.000000e-06,5.000000e-08"] +
      ["%d,%.2e,%.2e," % (i, 0.25 * i, -0.5 + 0.1 * i) for i in range(12)])
write("rigol_no_sequence.csv", ["CH1,Start,Increment,", "Volt,-2.000000e-03,1.000000e-05,"] +
      ["%.2e," % (1.2 - 0.2 * i) for i in range(6)])
write("rigol_time_column.csv", ["X,CH1,", "Second,Volt,"] +
      ["%.6e,%.3e," % (-1e-6 + i * 1e-7, 0.01 * i) for i in range(5)])

# --- Siglent: two-line header (with a BOM and CRLF), and full header with a stale unit stamp.
write("siglent_2line.csv", ["Source,CH2", "Second,Volt"] +
      ["%+.6E,%+.6E" % (-5e-7 + i * 1e-7, 1.25 - 0.5 * i) for i in range(6)], "\r\n", bom=True)
write("siglent_full_header.csv", [
    "Record Length,Analog:6", "Sample Interval,Analog:1.000000e-06",
    "Vertical Units,CH1:mV,CH2:V", "Vertical Scale,CH1:5.00e-02,CH2:1.00e+00",
    "Vertical Offset,CH1:0.00e+00,CH2:0.00e+00", "Horizontal Units,S",
    "Horizontal Scale,1.00e-05", "Model Number,SDS1104X-E", "Serial Number,SDSMMEBX000000",
    "Software Version,8.1.6.1.37R9", "Second,Volt,Value"] +
    ["%.8e,%.2e,%.2f" % (-3e-6 + i * 1e-6, 0.012 * i, 0.5 - 0.25 * i) for i in range(6)])

# --- PicoScope: French locale (';' and decimal comma, us, CRLF) and English locale.
def fr(x, fmt="%.8f"):
    return (fmt % x).replace(".", ",")


write("picoscope_fr.csv", ["Time;Channel A;Channel B", "(us);(V);(mV)", ""] +
      [";".join([fr(-10 + 0.8 * i), fr(-0.0003 + 0.5 * i), fr(35.5 - i)]) for i in range(8)],
      "\r\n")
write("picoscope_en.csv", ["Time,Channel A,Channel B", "(ms),(mV),(V)", ""] +
      ["%.8f,%.8f,%.8f" % (-1 + 0.05 * i, 12.5 * i, -0.25 + 0.05 * i) for i in range(6)])

# --- Generic tables.
write("generic_tab_header.tsv", ["time [ms]\tTX [V]\tRX [mV]"] +
      ["%.3f\t%.2f\t%.2f" % (0.01 * i, 0.1 * i, -1.5 * i) for i in range(5)])
write("generic_semicolon_decimal_comma.csv",
      [";".join([fr(0.001 * i, "%.3f"), fr(1.5 + i, "%.2f"), fr(-2.25 * i, "%.2f")]) for i in range(6)])
write("generic_whitespace.txt", ["  %.1e   %.2f" % (1e-3 * i, 2.0 * i - 1.0) for i in range(5)])
write("generic_values_only.csv", ["%.3f" % (0.5 - 0.125 * i) for i in range(4)])
write("generic_units_row.csv", ["Time,TX,RX", "ms,V,mV"] +
      ["%.2f,%.1f,%.1f" % (0.5 * i, 1.0 * i, 10.0 * i) for i in range(4)])

# --- Bad input: each file breaks one rule; the tests check file:line:column in the message.
with open(os.path.join(HERE, "bad_empty.csv"), "wb"):
    pass
write("bad_header_only.csv", ["x-axis,1,2", "second,Volt,Volt"])
write("bad_non_numeric.csv", ["x-axis,1,2", "second,Volt,Volt", "-2.0E-06,+1.0E-03,+2.0E-03",
                              "-1.9E-06,+1.0E-03,+2.0E-03", "-1.8E-06,+1.0E-03,oops"])
write("bad_nan.csv", ["time_s,a [V],b [V]", "0,1,2", "0.001,1,nan", "0.002,1,2"])
write("bad_inf_picoscope.csv", ["Time;Channel A", "(ms);(V)", "", "0,000;1,5", "0,100;\u221e"])
write("bad_decimal_comma.csv", ["time;ch"] + ["%.3f;%.2f" % (0.001 * i, i) for i in range(10)] +
      ["0.010;0,25"])
write("bad_non_monotonic.csv", ["time_s,a [V]", "0.000,1", "0.001,1", "0.001,1", "0.003,1"])
write("bad_non_uniform.csv", ["time_s,a [V]", "0.000,1", "0.001,1", "0.002,1", "0.004,1",
                              "0.005,1", "0.006,1"])
write("bad_missing_cell.csv", ["X,CH1,CH2,Start,Increment,", "Sequence,Volt,Volt,0.0e+00,1.0e-06",
                               "0,1.0e-01,2.0e-01,", "1,1.0e-01"])
write("bad_blank_line.csv", ["time_s,a [V]", "0.000,1", "0.001,1", "", "0.002,1"])
write("bad_sequence_gap.csv", ["X,CH1,Start,Increment,", "Sequence,Volt,0.0e+00,1.0e-06",
                               "0,1.0e-01,", "1,1.0e-01,", "3,1.0e-01,"])
write("bad_keysight_hole.csv", ["x-axis,1,2", "second,Volt,Volt", "-2.0E-06,+1.0E-03,+2.0E-03",
                                "-1.9E-06,+1.0E-03,", "-1.8E-06,+1.0E-03,+2.0E-03"])
write("bad_time_unit.csv", ["Time,Channel A", "(min),(V)", "", "0.0,1.0", "1.0,1.0"])
