. /vmtests/lib.sh
check "smoke: /dev/console exists" test -c /dev/console
