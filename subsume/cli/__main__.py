import sys

from subsume.cli.main import main

sys.exit(main())
