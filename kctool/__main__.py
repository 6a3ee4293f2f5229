from kctool.cli import main

raise SystemExit(main())
