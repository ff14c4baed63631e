// placeholder: implemented in the issue-7 work
