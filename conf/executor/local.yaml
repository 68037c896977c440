# cpgexp ... executor=local (the default): worker processes on this machine; --jobs N of them.
# auto: fork on Linux (no re-import per worker), spawn on macOS and Windows
start_method: auto
# a trial whose worker process died (killed, out of memory) runs again this many times,
# then is an error row; every other trial goes on
retries: 1
