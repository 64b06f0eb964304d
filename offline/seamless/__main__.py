import sys

from seamless.cli import main

sys.exit(main())
