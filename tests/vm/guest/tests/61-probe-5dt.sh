# The real 5DT USB glove source (hal/inputs), over hidraw and over libusb, reading
# the fake glove through glovebridge-probe capture: exact sensor counts, unplug
# reported as lost, replug picked up again without a restart.
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/fake5dt.sh
. /vmtests/bridge.sh

LINKS="5dt-usb-hidraw 5dt-usb-libusb"
checks_for() {
  echo "5dt-source[$1]: counts read equal the reports sent"
  echo "5dt-source[$1]: unplug reported as lost"
  echo "5dt-source[$1]: replug resumes the stream"
}
if b=$(missing_bin glovebridge-probe); then
  for l in $LINKS; do
    checks=$(checks_for $l)
    IFS='
'
    skip_all "binary $b missing" $checks
    unset IFS
  done
  exit 0
fi

fake5dt_report /tmp/p1.bin 100 1000 2000 3000 4095
fake5dt_report /tmp/p2.bin 4000 3000 2000 1000 50
gadget_remove $FAKE5DT
fake5dt_plug dummy_udc.1 || { fail "5dt-source: fake glove would not plug in"; exit 0; }
wait_for 10 hidraw_present $FAKE5DT_VID $FAKE5DT_PID || { fail "5dt-source: fake glove did not enumerate"; exit 0; }
fake5dt_stream /tmp/p1.bin /tmp/p2.bin &
bg_track $!

for link in $LINKS; do
  out=/tmp/cap-${link##*-}
  glovebridge-probe capture --source "$link vendor=0x5d70 product=0x0010 silence_ms=500 retry_ms=200" \
    --count 0 --duration-ms 5000 >$out.jsonl 2>$out.err &
  probe=$!
  bg_track $probe
  frames() { grep -c '"event":"frame"' $out.jsonl; }
  more_frames() { [ "$(frames)" -gt "$1" ]; }
  wait_for 10 more_frames 30
  fake5dt_unplug
  sleep 1.2
  n_unplugged=$(frames)
  fake5dt_plug dummy_udc.1
  wait $probe
  rc=$?

  # Every frame must be one of the two reports, in the glove's finger order.
  got=$(sed -n 's/.*"counts":\[\([0-9,]*\)\].*/\1/p' $out.jsonl | sort | uniq -c | awk '{print $2 "x" $1}' | tr '\n' ' ')
  odd=$(sed -n 's/.*"counts":\[\([0-9,]*\)\].*/\1/p' $out.jsonl | grep -cv '^100,1000,2000,3000,4095$\|^4000,3000,2000,1000,50$')
  if [ "$(frames)" -ge 30 ] && [ "$odd" = 0 ]; then
    pass "5dt-source[$link]: counts read equal the reports sent ($got)"
  else
    fail "5dt-source[$link]: counts read equal the reports sent: $(frames) frames, $odd unexpected: $got; $(tr '\n' '|' <$out.err | cut -c1-300)"
  fi
  if grep -q '"event":"lost"' $out.jsonl; then
    pass "5dt-source[$link]: unplug reported as lost"
  else
    fail "5dt-source[$link]: unplug reported as lost: no lost event (exit $rc)"
  fi
  # Frames after the lost event: the source found the glove again by itself.
  after=$(sed -n '/"event":"lost"/,$p' $out.jsonl | grep -c '"event":"frame"')
  if [ "$rc" = 0 ] && [ "$after" -ge 10 ]; then
    pass "5dt-source[$link]: replug resumes the stream ($n_unplugged frames before, $after after)"
  else
    fail "5dt-source[$link]: replug resumes the stream: exit $rc, $after frames after the loss; $(grep -v '"frame"' $out.jsonl | tr '\n' ' '); stderr: $(tr '\n' '|' <$out.err | cut -c1-300)"
  fi
  wait_for 10 hidraw_present $FAKE5DT_VID $FAKE5DT_PID
done
bg_cleanup
gadget_remove $FAKE5DT
