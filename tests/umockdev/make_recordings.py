#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the umockdev replay files for tests/test_usb.c and tests/test_hid.c.

The device descriptions (*.umockdev) are written by hand; this script writes
the transfer recordings, whose payload is long: a 32-bit LCG
(s = s * 1103515245 + 12345 mod 2^32, value = s >> 16) that the C tests
regenerate to check every delivered sample.

  ioctl format (usbdevfs): USBDEVFS_REAPURBNDELAY ret type endpoint status
      flags buffer_length actual_length error_count HEXDATA
      type 3 = bulk; status 0, -32 (EPIPE: stall), -19 (ENODEV: unplug).
  script format (hidraw):  r DELAY_MS DATA  with bytes < 32 as ^(b+64).

--check regenerates into memory and compares with the files on disk.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
XFER = 512          # bytes per bulk transfer (platform/usb_libusb.c)
RAW_EP = 0x86       # ChaosKey raw endpoint
COOKED_EP = 0x85
HID_REPORT = 64     # report ID 1 + 63 data bytes


def lcg(seed):
    s = seed & 0xFFFFFFFF
    while True:
        s = (s * 1103515245 + 12345) & 0xFFFFFFFF
        yield s >> 16


def urb(ep, status, data):
    hexdata = "".join("%02X" % b for b in data)
    return "USBDEVFS_REAPURBNDELAY 0 3 %d %d 0 %d %d 0 %s\n" % (
        ep, status, XFER, len(data), hexdata)


def raw_transfers(gen, count):
    out = ""
    for _ in range(count):
        data = bytearray()
        for _ in range(XFER // 2):
            v = next(gen) & 0x0FFF
            data += bytes([v & 255, v >> 8])
        out += urb(RAW_EP, 0, data)
    return out


def usb_files():
    files = {}
    files["usb-ok.ioctl"] = raw_transfers(lcg(1), 10)
    files["usb-unplug.ioctl"] = raw_transfers(lcg(2), 5) + urb(RAW_EP, -19, b"")
    files["usb-stall.ioctl"] = raw_transfers(lcg(3), 5) + urb(RAW_EP, -32, b"")
    files["usb-stuck.ioctl"] = urb(RAW_EP, 0, bytes([0x23, 0x01] * (XFER // 2))) * 4
    g = lcg(4)
    files["usb-cooked.ioctl"] = "".join(
        urb(COOKED_EP, 0, bytes(next(g) & 255 for _ in range(XFER))) for _ in range(6))
    return files


def hid_byte(v):
    # 32 and 94 share the script escape "^`"; keep them out of the model.
    b = v & 255
    return b + 1 if b in (32, 94) else b


def esc(data):
    out = bytearray()
    for b in data:
        if b < 32:
            out += bytes([94, b + 64])
        else:
            out.append(b)
    return bytes(out)


def hid_reports(gen, count, report_id=1):
    out = b""
    for _ in range(count):
        rep = bytes([report_id]) + bytes(hid_byte(next(gen)) for _ in range(HID_REPORT - 1))
        out += b"r 0 " + esc(rep) + b"\n"
    return out


def hid_files():
    files = {}
    files["hid-ok.script"] = hid_reports(lcg(5), 24)
    files["hid-stop.script"] = hid_reports(lcg(6), 18)
    g = lcg(7)
    files["hid-bad.script"] = hid_reports(g, 17) + hid_reports(g, 1, report_id=2)
    return files


def hid_ioctl():
    rd = "0600FF0901A1018501150026FF007508953F09018102C0"
    body = "%02X000000" % (len(rd) // 2) + rd
    body += "00" * (4100 - len(body) // 2)   # struct hidraw_report_descriptor
    return ("@DEV /dev/hidraw0\nHIDIOCGRDESCSIZE 0 %02X000000\nHIDIOCGRDESC 0 %s\n"
            % (len(rd) // 2, body))


def main():
    files = {}
    files.update(usb_files())
    files.update(hid_files())
    files["hid-rng.ioctl"] = hid_ioctl()
    check = len(sys.argv) > 1 and sys.argv[1] == "--check"
    bad = 0
    for name, text in sorted(files.items()):
        data = text.encode() if isinstance(text, str) else text
        path = os.path.join(HERE, name)
        if check:
            with open(path, "rb") as f:
                if f.read() != data:
                    print("make_recordings.py: %s differs" % name)
                    bad += 1
        else:
            with open(path, "wb") as f:
                f.write(data)
    if check and not bad:
        print("umockdev recordings: %d files agree" % len(files))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
