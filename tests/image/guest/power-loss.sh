#!/bin/sh
# The guest's side of the power-loss test (tests/image/power-loss.sh), run by
# powerloss.service early in every boot of the same disk. First the checks of
# what the last kill left (none on the first boot): the state partition's fsck
# found nothing to repair and it is mounted read-write, the model in use parses
# and is the old or the new one of the store the kill cut (the host passes the
# hashes this script printed in the boot before, powerloss.expect=OLD,NEW),
# every recording is whole, and the bridge is active. Then, unless this is the
# last boot (powerloss.last=1), it stores calibrations and writes recordings
# in a loop, as the bridge's user, until the host kills the machine.
exec >/dev/ttyAMA0 2>&1
arg() { tr ' ' '\n' </proc/cmdline | sed -n "s/^powerloss\.$1=//p"; }
boot=$(arg boot)
expect=$(arg expect)
CI=/boot/firmware/ci
export VMT_RESULTS=/run/powerloss-results
: >"$VMT_RESULTS"
. $CI/lib.sh
. $CI/waits.sh # wait_for, bounded by the guest's clock
STATE=/var/lib/glovebridge
REC=$STATE/recordings
echo "powerloss: boot $boot, up $(cut -d' ' -f1 /proc/uptime) s"

as_bridge() { setpriv --reuid=glovebridge --regid=glovebridge --clear-groups "$@"; }
sha() { sha256sum "$1" 2>/dev/null | cut -d' ' -f1; }

# fsck of gb-state (systemd-fsck before the mount runs e2fsck, with -y as the
# image's cmdline.txt says fsck.repair=yes; its lines are in the journal).
# After a kill two things are expected and are no repair: replaying the
# journal (ext4's own crash recovery) and setting the superblock's free inode
# and block counts, which the kernel writes only at unmount (e2fsck's problem
# table marks them PR_PREEN_NOMSG: said only outside preen mode, as here). Any
# other line (an orphan cleared, a bitmap or a count in a group fixed, "RUN
# fsck MANUALLY") is a repair, and so is a failed fsck unit.
fsck_unit=$(systemd-escape -p --template=systemd-fsck@.service /dev/disk/by-label/gb-state)
fsck_log=$(journalctl -b -o cat --no-pager -u "$fsck_unit")
echo "$fsck_log" | sed 's/^/powerloss: fsck: /'
expected='e2fsck [0-9.]+ \(.*\)|gb-state: recovering journal|gb-state: clean, .*|Setting free (inodes|blocks) count to [0-9]+ \(was [0-9]+\)'
repairs=$(echo "$fsck_log" | grep -vE "^($expected|)\$" |
  grep -vE '^(Starting|Finished) systemd-fsck@' | tr '\n' '|')
result=$(systemctl show -P Result "$fsck_unit")
check "power: fsck of gb-state ran, succeeded ($result) and found it clean" \
  sh -c "[ $result = success ] && echo \"\$1\" | grep -q '^gb-state: clean, '" sh "$fsck_log"
check "power: fsck of gb-state repaired nothing (${repairs:-only: $(echo "$fsck_log" | grep -c 'recovering journal') journal replay})" [ -z "$repairs" ]
ext4=$(dmesg | grep -E 'EXT4-fs (error|warning)' | tr '\n' '|')
check "power: no ext4 error or warning in the kernel's log (${ext4:-none})" [ -z "$ext4" ]
check "power: gb-state mounted read-write on $STATE" \
  sh -c "[ \"\$(findmnt -no LABEL $STATE)\" = gb-state ] && findmnt -no OPTIONS $STATE | grep -Eq '^rw(,|$)'"

# Two calibrations to alternate between (eq. 4 readings: 0 to 90 degrees, the
# second set a little off the first), so every store changes the model.
printf 'mcp_deg,thumb,index,middle,ring,little\n0,512,498,530,505,470\n30,901,930,950,911,860\n60,1301,1330,1350,1311,1260\n90,1701,1730,1750,1711,1660\n' >/tmp/cal-a.csv
printf 'mcp_deg,thumb,index,middle,ring,little\n0,500,490,520,500,460\n30,910,940,960,920,870\n60,1320,1340,1370,1330,1270\n90,1720,1750,1770,1730,1680\n' >/tmp/cal-b.csv

# The model in use: it parses (the package's reader, through glovectl) and is
# one of the two the last store was between.
model=$STATE/right.gbm
in_use=$(sha $model)
check "power: the model in use ($model) parses" \
  glovectl calibrate --readings /tmp/cal-a.csv --model $model --out /tmp/parsed.gbm >/dev/null
if [ -n "$expect" ]; then
  check "power: the model in use is the old or the new one (${in_use:-none}; expected one of $expect)" \
    sh -c "echo ,$expect, | grep -q ,$in_use,"
else
  echo "powerloss: boot $boot: no store cut before this boot (model ${in_use:-none})"
fi

# Recordings: every one is whole (the writer replaces a recording only by a
# complete one): glovectl's reader plays it back in full, all its frames. (The
# simulated source is noisy, so recordings of different boots differ: each is
# checked on its own, not against one reference.)
src_frames=150
timeout 120 glovebridge --board /etc/glovebridge/boards/sim.board --view json 2>/dev/null |
  glovectl record --from json - --out /tmp/src.csv --frames $src_frames 2>/dev/null
n=0 bad=''
for f in "$REC"/*.csv; do
  [ -e "$f" ] || continue
  n=$((n + 1))
  rm -f /tmp/reread.csv
  glovectl record --from play "$f" --out /tmp/reread.csv 2>/dev/null &&
    [ "$(wc -l <"$f")" -eq $((src_frames + 1)) ] && [ "$(wc -l </tmp/reread.csv)" -eq $((src_frames + 1)) ] ||
    bad="$bad $(basename "$f"):$(wc -l <"$f")lines"
done
check "power: the $n recordings are whole (${bad:-each plays back, all $src_frames frames})" [ -z "$bad" ]
stale=$(find "$STATE" "$REC" -maxdepth 1 -name '.*.??????' 2>/dev/null | wc -l)
echo "powerloss: boot $boot: $stale temporaries a killed writer left (the next write of their target removes those over ten minutes old)"

# The bridge started, with that model (it refuses a file that does not parse).
if wait_for 180 unit_active glovebridge.service; then pass "power: glovebridge.service active"; else
  fail "power: glovebridge.service active: $(systemctl is-active glovebridge.service); $(journalctl -b -u glovebridge.service -o cat --no-pager | tail -n 8 | tr '\n' '|')"
fi
check "power: the bridge runs the model in use (its start line names $model)" \
  sh -c "journalctl -b -u glovebridge.service -o cat --no-pager | grep -q 'model: $model,'"

passed=$(grep -c '^pass$' "$VMT_RESULTS")
failed=$(grep -c '^fail$' "$VMT_RESULTS")
echo "POWERLOSS BOOT $boot: $passed passed, $failed failed"
[ "$(arg last)" = 1 ] && exit 0

# The store loop. Each turn says what it stores (the host kills the machine at
# a random moment after the first such line), stores the other calibration in
# the model in use (glovectl calibrate: model::write_model_file, the store of a
# button or page calibration), then writes a recording into the state partition.
ha=$(glovectl calibrate --readings /tmp/cal-a.csv --model $model --out /tmp/a.gbm >/dev/null && sha /tmp/a.gbm)
hb=$(glovectl calibrate --readings /tmp/cal-b.csv --model $model --out /tmp/b.gbm >/dev/null && sha /tmp/b.gbm)
as_bridge mkdir -p $REC
i=0
while :; do
  old=$(sha $model)
  if [ "$old" = "$ha" ]; then cal=b new=$hb; else cal=a new=$ha; fi
  echo "POWERLOSS STORING $i old=$old new=$new"
  as_bridge glovectl calibrate --readings /tmp/cal-$cal.csv --model $model >/dev/null ||
    echo "POWERLOSS: store $i failed"
  as_bridge glovectl record --from play /tmp/src.csv --out $REC/rec-$((i % 3)).csv 2>/dev/null ||
    echo "POWERLOSS: recording $i failed"
  i=$((i + 1))
done
