# One recognised sentence from a phone's speech-to-text app (Section 3.3 of the thesis).
# Publish it on /speech; verbal_perception identifies the sender by device_address through
# the Human database, analyses the text and answers on /considerate/verbal/result.
Header header               # stamp: when the phone recognised the text (logged only; the
                            # instructions start when the robot receives the text)
string device_address       # the phone's address (its IP address in the thesis), exactly as
                            # registered in the Human database (case and outer spaces ignored)
string text                 # the recognised sentence: UTF-8, at most 8192 bytes
