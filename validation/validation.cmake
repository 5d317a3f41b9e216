# validation suites register here
