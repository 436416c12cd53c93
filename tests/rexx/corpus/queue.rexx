/* PUSH, QUEUE, PULL, QUEUED */
queue 'first line'
queue 'second line'
push 'pushed'
say queued()
pull a
parse pull b c
say a '|' b '|' c
say queued()
